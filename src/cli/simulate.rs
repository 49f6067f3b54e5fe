//! `aerostab simulate CASE --wind U [--perturb x=0.1,y=0.1,z=0.1,phi=0.01,theta=0.01,psi=0.01]
//! [--duration 60] [--interval 0.1] [--out DIR] [--set k=v]…`, and with `--turbulence
//! [--records N] [--seed S] [--intensities 0.01,0.04,0.08]` the Monte Carlo in turbulence
//! ([`crate::simulate::turbulence`]).

use std::path::PathBuf;

use super::args::SimulateArgs;
use super::error::CliError;
use super::out;
use crate::analysis::analyze;
use crate::budget::Estimate;
use crate::format::fmt_num;
use crate::model::{load_case_recorded, Model};
use crate::report::folder::write_folder;
use crate::report::simulation_files::{simulation_files, INTEGRATOR};
use crate::simulate::{simulate, Perturbation};

/// `x=0.1,phi=0.01,…` → a perturbation (unnamed components are zero).
pub fn parse_perturbation(text: &str) -> Result<Perturbation, String> {
    let mut p = Perturbation::THESIS.scaled(0.0);
    for part in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (k, v) = part
            .split_once('=')
            .ok_or_else(|| format!("--perturb {text}: `{part}` is not key=value"))?;
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|_| format!("--perturb {text}: `{v}` is not a number"))?;
        if !v.is_finite() {
            return Err(format!("--perturb {text}: `{k}` must be finite"));
        }
        let slot = match k.trim() {
            "x" => &mut p.x,
            "y" => &mut p.y,
            "z" => &mut p.z,
            "phi" => &mut p.phi,
            "theta" => &mut p.theta,
            "psi" => &mut p.psi,
            other => {
                return Err(format!(
                    "--perturb {text}: unknown variable `{other}` (x, y, z [m], phi, theta, psi [rad])"
                ))
            }
        };
        *slot = crate::format::unsigned_zero(v);
    }
    Ok(p)
}

/// Largest angle inside the linear range [rad].
pub const LARGE_ANGLE: f64 = 0.5;
/// Largest position, as a fraction of the length the aerostat swings on (the tether;
/// a network's leash), inside the linear range.
pub const LARGE_POSITION: f64 = 0.1;

/// The length the aerostat swings on, for [`large_perturbation`]: (its name, [m]).
pub fn swing_length(case: &crate::model::Case) -> (&'static str, f64) {
    match (&case.network, &case.tether) {
        (Some(n), _) => ("leash length", n.leash.length),
        (None, Some(t)) => ("tether length", t.length),
        (None, None) => ("tether length", f64::INFINITY),
    }
}

/// Which components of `p` are large (|angle| > [`LARGE_ANGLE`] rad, |position| >
/// [`LARGE_POSITION`] × `length`, the `what` of [`swing_length`]); none when all are small.
pub fn large_perturbation(p: &Perturbation, (what, length): (&str, f64)) -> Option<String> {
    let mut big = vec![];
    for (name, v) in [("x", p.x), ("y", p.y), ("z", p.z)] {
        if v.abs() > LARGE_POSITION * length {
            big.push(format!(
                "|{name}| = {} m > {} × {what}",
                fmt_num(v.abs()),
                LARGE_POSITION
            ));
        }
    }
    for (name, v) in [("phi", p.phi), ("theta", p.theta), ("psi", p.psi)] {
        if v.abs() > LARGE_ANGLE {
            big.push(format!("|{name}| = {} rad > {LARGE_ANGLE} rad", fmt_num(v.abs())));
        }
    }
    (!big.is_empty()).then(|| big.join(", "))
}

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let (case, provenance) = load_case_recorded(&args.case.case, &args.case.overrides)?;
    if args.turbulence {
        return run_turbulence(args, &case, &provenance);
    }
    let bad = |what: &str, v: f64| {
        CliError::BadArgument(format!("--{what}: must be a finite number > 0 s, got {}", fmt_num(v)))
    };
    super::speeds::single("--wind", args.wind)?;
    if !(args.duration.is_finite() && args.duration > 0.0) {
        return Err(bad("duration", args.duration));
    }
    if !(args.interval.is_finite() && args.interval > 0.0) {
        return Err(bad("interval", args.interval));
    }
    if args.duration < args.interval {
        return Err(CliError::BadArgument(format!(
            "--duration: must be at least the output interval (--interval {} s), got {} s",
            fmt_num(args.interval),
            fmt_num(args.duration)
        )));
    }
    let perturbation = match &args.perturb {
        Some(p) => parse_perturbation(p).map_err(CliError::BadArgument)?,
        // A point-mass sphere has no rotation: the thesis' translations only.
        None if case.network.is_some() && case.aerostat.is_none() => Perturbation {
            phi: 0.0,
            theta: 0.0,
            psi: 0.0,
            ..Perturbation::THESIS
        },
        None => Perturbation::THESIS,
    };
    let sampled = case
        .control
        .as_ref()
        .is_some_and(|c| c.enabled && c.delay_model == crate::model::control_case::DelayModel::Sampled);
    if sampled && (args.out.is_some() || args.turbulence) {
        return Err(CliError::BadArgument(format!(
            "control.delay_model: the sampled controller's run is reported as text only: {} is not available with `sampled`",
            if args.turbulence { "--turbulence" } else { "--out" }
        )));
    }
    // The analysis, then the run at its own work limit; its samples, linear and nonlinear.
    let samples = (args.duration / args.interval + 1.0).min(crate::simulate::MAX_OUTPUT_SAMPLES as f64);
    let swing = swing_length(&case);
    Estimate::sequential(case.budget_elements(), 1.0)
        .plus(crate::budget::SIMULATE_SECONDS, samples * 2.0 * 7.0 * 8.0)
        .check("simulate", args.case.allow_long)?;
    let model = if case.network.is_some() {
        crate::trim::system::model_of(&case)?
    } else {
        Model::from_validated(&case)
    };
    let a = analyze(&model, args.wind, &case.settings)?;
    if model.control().is_some_and(|c| c.sampled) {
        // `delay_model: sampled`: the sampled controller's run (crate::simulate::sampled).
        use crate::simulate::sampled::{render, simulate_sampled};
        let r = simulate_sampled(&model, &a, &case.settings, perturbation, args.duration)?;
        return out(&render(&provenance.title(&case.name), &r));
    }
    let s = simulate(&model, &a, perturbation, args.duration, args.interval)?;
    let dir = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("reports").join(format!(
            "{}-simulate-U{}",
            provenance.folder_name(&case.name),
            args.wind
        ))
    });
    write_folder(&dir, &simulation_files(&case, &provenance, &s)?, args.force)?;
    let mut text = format!(
        "case {}, U = {} m/s: {} s from the trim + perturbation x = {} m, y = {} m, z = {} m, φ = {} rad, θ = {} rad, ψ = {} rad\nintegrator: {INTEGRATOR}; |λ|max = {:.1} 1/s, h = {:.3e} s\nagreement (RMS of nonlinear − linear over RMS of linear):\n",
        provenance.title(&case.name),
        args.wind,
        s.duration,
        perturbation.x,
        perturbation.y,
        perturbation.z,
        perturbation.phi,
        perturbation.theta,
        perturbation.psi,
        s.fastest_eigenvalue,
        s.step
    );
    let width = s
        .variables
        .iter()
        .map(|v| v.name.chars().count())
        .max()
        .unwrap_or(0)
        .max(6);
    for ((v, a), only) in s.variables.iter().zip(&s.agreement).zip(&s.nonlinear_only) {
        text.push_str(&format!(
            "  {:<width$} {}\n",
            v.name,
            match (a, only) {
                (Some(x), _) => format!("{:.2} %", 100.0 * x),
                (None, true) => "– (not excited linearly: excited only by the nonlinear response)".into(),
                (None, false) => "– (not excited)".into(),
            }
        ));
    }
    if let Some(why) = large_perturbation(&perturbation, swing) {
        text.push_str(&format!(
            "WARNING the perturbation is large ({why}): far outside the linear range, the linear response is no reference\n"
        ));
    }
    for w in &s.validity_warnings {
        text.push_str(&format!(
            "WARNING outside the model's validity ({}): {w}\n",
            w.kind.as_str()
        ));
    }
    text.push_str(&format!("report: {}/response.svg\n", dir.display()));
    out(&text)?;
    Ok(())
}

/// `--intensities 0.01,0.04` → the list (the rules are the settings').
fn parse_intensities(text: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|p| super::args::user_number(p).map_err(|e| CliError::BadArgument(format!("--intensities {text}: {e}"))))
        .collect()
}

/// `simulate --turbulence`: the Monte Carlo, its report folder and table.
fn run_turbulence(
    args: &SimulateArgs,
    case: &crate::model::Case,
    provenance: &crate::model::Provenance,
) -> Result<(), CliError> {
    use crate::report::turbulence_files::{render_turbulence, turbulence_files};
    use crate::simulate::turbulence::{monte_carlo, MonteCarloSettings, TurbulenceError};
    super::speeds::single("--wind", args.wind)?;
    let defaults = MonteCarloSettings::defaults();
    let settings = MonteCarloSettings {
        records: args.records.unwrap_or(defaults.records),
        duration: args.duration,
        interval: args.interval,
        seed: args.seed.unwrap_or(defaults.seed),
        intensities: match &args.intensities {
            Some(t) => parse_intensities(t)?,
            None => defaults.intensities,
        },
    };
    settings.validate().map_err(|e| CliError::BadArgument(e.to_string()))?;
    Estimate::sequential(case.budget_elements(), 1.0 + settings.intensities.len() as f64)
        .plus(crate::budget::SIMULATE_SECONDS, 0.0)
        .check("simulate", args.case.allow_long)?;
    let model = crate::trim::system::model_of(case)?;
    let a = analyze(&model, args.wind, &case.settings)?;
    let mc = monte_carlo(case, &model, &a, &settings).map_err(|e| match e {
        TurbulenceError::Response(r) => CliError::Response(r),
        TurbulenceError::NotStationary { message } => CliError::NotStationary(message),
        e if e.is_limit() => CliError::BadArgument(e.to_string()),
        e => CliError::NotStationary(e.to_string()),
    })?;
    let dir = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("reports").join(format!(
            "{}-turbulence-U{}",
            provenance.folder_name(&case.name),
            args.wind
        ))
    });
    let title = provenance.title(&case.name);
    write_folder(&dir, &turbulence_files(case, provenance, &mc), args.force)?;
    out(&format!(
        "{}report: {}/turbulence.txt\n",
        render_turbulence(&title, &mc),
        dir.display()
    ))?;
    Ok(())
}
