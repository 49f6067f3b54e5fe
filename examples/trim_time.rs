//! Trim timings at large element counts, without the analysis (whose dense eigen work
//! does not scale to them): `cargo run --release --example trim_time -- [CASE] [N,…]`.
//! Prints per n and speed: the convex stage (pitch balance + chain SOCPs), the whole trim
//! from scratch, a continuation trim from U − 1 m/s, and the trim's counts and residual.

use std::time::Instant;

use aerostab::model::{load_case, Model};
use aerostab::trim::conic::ClarabelBackend;
use aerostab::trim::convex_stage::convex_stage;
use aerostab::trim::pitch::trim_pitch;
use aerostab::trim::{attachment_pitch_seed, trim, trim_from};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args.first().map_or("cases/baseline.json", String::as_str);
    let counts: Vec<usize> = args
        .get(1)
        .map_or("200,1000,2000", String::as_str)
        .split(',')
        .map(|s| s.parse().map_err(|e| format!("element count `{s}`: {e}")))
        .collect::<Result<_, _>>()?;
    println!("    n     U  pitch [ms]  convex stage [ms]  trim [s]  continuation [s]  alternations  qp its  newton  reused  residual");
    for n in counts {
        let mut case = load_case(std::path::Path::new(path), &[]).map_err(|e| e.to_string())?;
        case.tether.as_mut().expect("the baseline is a single tether").elements = n;
        let model = Model::from_case(&case).map_err(|e| e.to_string())?;
        let s = &case.settings.trim;
        for u in [0.0, 10.0] {
            let position = nalgebra::Vector3::new(0.0, 0.0, model.tether().length);
            let t0 = Instant::now();
            let _ = trim_pitch(&model, u, &position, attachment_pitch_seed(&model), &|_| true);
            let pitch = t0.elapsed().as_secs_f64();
            let t0 = Instant::now();
            let stage = convex_stage(&model, u, s, &ClarabelBackend).map_err(|f| f.message)?;
            let convex = t0.elapsed().as_secs_f64();
            let t0 = Instant::now();
            let t = trim(&model, u, s).map_err(|e| e.to_string())?;
            let whole = t0.elapsed().as_secs_f64();
            let seed = trim(&model, (u - 1.0).max(0.0), s).map_err(|e| e.to_string())?;
            let t0 = Instant::now();
            let c = trim_from(&model, u, s, &seed).map_err(|e| e.to_string())?;
            let continuation = t0.elapsed().as_secs_f64();
            println!(
                "{n:>5} {u:>5.1} {:>11.2} {:>18.1} {whole:>9.3} {continuation:>17.3} {:>13} {:>7} {:>7} {:>7} {:>9.2e}  {:?} / {:?}",
                pitch * 1e3,
                convex * 1e3,
                stage.record.alternations,
                stage.record.qp_iterations,
                t.newton_iterations,
                t.reused_jacobian_steps,
                t.residual,
                t.status,
                c.status
            );
        }
    }
    Ok(())
}
