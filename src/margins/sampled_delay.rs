//! The delay margin of a sampled-data loop (`delay_model: sampled`, [`crate::margins::sampled`]): the
//! latency enters as d = round(τ_L/T_s) whole samples, so the verdict is a step function of
//! τ_L and the margin is integer-valued: the largest stable d·T_s, the next sample being
//! unstable. From the case's d₀: d₀ + 1, d₀ + 2, d₀ + 4, … up to the cap (the smaller of
//! [`crate::margins::sampled::MAX_SHIFT`] samples and [`super::DELAY_CAP`]), then bisection on the
//! integers to adjacent samples. The checks are fresh evaluations at the two samples.

use super::{Check, Loop, Margin, MarginError, DELAY_CAP};
use crate::format::fmt_num;

/// The margin and its note (see the module doc).
pub(super) fn margin(l: &Loop) -> Result<(Option<Margin>, Option<String>), MarginError> {
    let c = l.model.control().expect("a controlled model");
    let period = c.sample_period;
    let d0 = crate::margins::sampled::shift_of(l.latency, period).map_err(|source| MarginError::Sampled {
        what: "the case's latency".into(),
        source,
    })?;
    let cap = crate::margins::sampled::MAX_SHIFT.min((DELAY_CAP / period).floor() as usize);
    let at = |d: usize| l.delayed(d as f64 * period);
    let (mut lo, mut step) = (d0, 1usize);
    let (mut hi, mut hi_point) = loop {
        if lo >= cap {
            return Ok((
                None,
                Some(format!(
                    "no delay margin: the sampled loop is stable up to d = {cap} samples (τ_L = {} s)",
                    fmt_num(cap as f64 * period)
                )),
            ));
        }
        let d = (d0 + step).min(cap);
        let p = at(d)?;
        if !p.stable {
            break (d, p);
        }
        lo = d;
        step *= 2;
    };
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        let p = at(mid)?;
        if p.stable {
            lo = mid;
        } else {
            (hi, hi_point) = (mid, p);
        }
    }
    let check = |d: usize, expected_stable: bool| -> Result<Check, MarginError> {
        let p = at(d)?;
        Ok(Check {
            value: d as f64 * period,
            expected_stable,
            stable: p.stable,
            passed: p.stable == expected_stable,
            failing: p.failing,
        })
    };
    let value = lo as f64 * period;
    let note = format!(
        "sampled loop: the latency is d = round(τ_L/T_s) whole samples, so the delay margin is the largest stable d·T_s = {} s (d = {lo}); d = {hi} (τ_L = {} s) is unstable",
        fmt_num(value),
        fmt_num(hi as f64 * period)
    );
    Ok((
        Some(Margin {
            value,
            stable_side: value,
            unstable_side: hi as f64 * period,
            bisection_midpoint: value,
            refinement: super::refine::Refined::Unrefined {
                reason: "the sampled loop's latency is whole samples: no σ = 0 between them".into(),
            },
            mode: hi_point.failing.first().cloned(),
            inside: check(lo, true)?,
            outside: check(hi, false)?,
        }),
        Some(note),
    ))
}
