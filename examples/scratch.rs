use aerostab::model::*;
use aerostab::simulate::*;
fn main() {
    let case = load_case(std::path::Path::new("cases/baseline.json"), &[]).unwrap();
    let model = Model::from_case(&case);
    let a = aerostab::analysis::analyze(&model, 2.0, &case.settings).unwrap();
    let p = Perturbation {
        x: 0.0,
        y: 0.05,
        z: 0.0,
        phi: 0.0,
        theta: 0.0,
        psi: 0.0,
    };
    let t0 = std::time::Instant::now();
    let s = simulate(&model, &a, p, 1500.0, 0.5);
    let env = |v: &Vec<[f64; 6]>, from: f64, to: f64| {
        s.times
            .iter()
            .zip(v)
            .filter(|(t, _)| **t >= from && **t < to)
            .map(|(_, x)| x[1].abs())
            .fold(0.0, f64::max)
    };
    println!("time {:?} agreement {:?}", t0.elapsed(), s.agreement);
    for (f, t) in [(100.0, 300.0), (1300.0, 1500.0)] {
        println!("{f}-{t}: nl {} lin {}", env(&s.nonlinear, f, t), env(&s.linear, f, t));
    }
    let m = a
        .block(aerostab::linearize::BlockKind::Lateral)
        .named("pendulum")
        .next()
        .unwrap();
    println!("sigma {}", m.metrics.sigma);
}
