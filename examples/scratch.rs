use aerostab::model::*;
fn main() {
    let u: f64 = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(1.0);
    let extra: Vec<String> = std::env::args().skip(2).collect();
    let case = load_case(std::path::Path::new("cases/baseline.json"), &extra).unwrap();
    let model = Model::from_case(&case);
    let a = aerostab::analysis::analyze(&model, u, &case.settings).unwrap();
    println!("coupling {:?} step_err {:?}", a.coupling, a.state_matrix.step_error);
    for b in &a.blocks {
        println!("== {:?}", b.kind);
        for m in &b.modes {
            let s = &m.energy_shares;
            println!("{:24} wn={:9.5} zeta={:?} Tn={:?} conf={:.2} stab={:?} fd={:.1e} | ax {:.2}/{:.2} nor {:.2}/{:.2} lat {:.2}/{:.2} r {:.2} p {:.2} y {:.2} ref={:?}",
              m.name, m.metrics.omega_n, m.metrics.zeta.map(|z| (z*1e4).round()/1e4), m.metrics.period_n.map(|t| (t*1000.0).round()/1000.0), m.confidence, m.metrics.stability, m.fd_uncertainty,
              s.tether_axial, s.aerostat_axial, s.tether_normal, s.aerostat_normal, s.tether_lateral, s.aerostat_lateral, s.roll, s.pitch, s.yaw,
              m.reference.as_ref().map(|r| (r.point_mass, r.lumped_chain, r.continuum)));
            if b.kind == aerostab::linearize::BlockKind::Lateral && m.metrics.omega_n < 6.0 {
                let idx = |n: &str| b.states.iter().position(|x| x == n).unwrap();
                let psi = m.vector[idx("aerostat.psi")].norm();
                let phi = m.vector[idx("aerostat.phi")].norm();
                let y = m.vector[idx("aerostat.y")].norm();
                println!(
                    "      ratio psi*L/y = {:.2}  phi*11/y = {:.2}",
                    psi * 311.0 / y,
                    phi * 11.0 / y
                );
            }
            if std::env::var("VEC").is_ok()
                && b.kind == aerostab::linearize::BlockKind::Lateral
                && m.metrics.omega_n < 2.0
            {
                for (k, name) in b.states.iter().enumerate() {
                    if name.starts_with("aerostat") || name.starts_with("node9") || name.starts_with("node5") {
                        let c = m.vector[k];
                        println!("     {name:16} {:+.4} {:+.4}i |{:.4}|", c.re, c.im, c.norm());
                    }
                }
            }
        }
    }
}
#[allow(dead_code)]
fn x() {}
