//! Globally adaptive Gauss–Kronrod (7, 15) quadrature of a real matrix-valued integrand over
//! given panels (Piessens et al. 1983, QUADPACK's QAG): every panel gets the 15-point Kronrod
//! value and the error estimate `‖K15 − G7‖_F` (the embedded 7-point Gauss rule's error, a
//! conservative bound for the Kronrod value); the panel with the largest estimate is halved
//! until the sum of the estimates is at most `max(abs_tol, rel_tol‖I‖_F)`.

use nalgebra::DMatrix;

use super::error::LyapunovError;

/// Kronrod nodes on [−1, 1] (the positive half, descending; the last is 0).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights for XGK.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for the nodes XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Evaluations of the integrand per panel.
pub const PANEL_EVALUATIONS: usize = 15;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    pub relative: f64,
    pub absolute: f64,
    pub max_evaluations: usize,
}

/// The integral, its error estimate and the evaluations used.
#[derive(Debug, Clone, PartialEq)]
pub struct Integral {
    pub value: DMatrix<f64>,
    pub error: f64,
    pub evaluations: usize,
}

struct Panel {
    a: f64,
    b: f64,
    value: DMatrix<f64>,
    error: f64,
}

fn panel<F>(f: &mut F, a: f64, b: f64) -> Result<Panel, LyapunovError>
where
    F: FnMut(f64) -> Result<DMatrix<f64>, LyapunovError>,
{
    let (centre, half) = ((a + b) / 2.0, (b - a) / 2.0);
    let mid = f(centre)?;
    let mut kronrod = &mid * WGK[7];
    let mut gauss = &mid * WG[3];
    for k in 0..7 {
        let sum = f(centre - half * XGK[k])? + f(centre + half * XGK[k])?;
        kronrod += &sum * WGK[k];
        if k % 2 == 1 {
            gauss += &sum * WG[k / 2];
        }
    }
    let error = (&kronrod - &gauss).norm() * half.abs();
    Ok(Panel {
        a,
        b,
        value: kronrod * half,
        error,
    })
}

/// ∫ f over the panels `points[k]..points[k+1]` (increasing), adaptively refined.
pub fn integrate<F>(mut f: F, points: &[f64], tolerance: &Tolerance) -> Result<Integral, LyapunovError>
where
    F: FnMut(f64) -> Result<DMatrix<f64>, LyapunovError>,
{
    if points.len() < 2 {
        return Err(LyapunovError::InvalidInput {
            name: "quadrature panels",
            rule: format!("{} points make no panel", points.len()),
        });
    }
    let initial = (points.len() - 1) * PANEL_EVALUATIONS;
    if initial > tolerance.max_evaluations {
        return Err(LyapunovError::InvalidInput {
            name: "QuadratureSettings.max_evaluations",
            rule: format!(
                "{} is below the {initial} evaluations of the {} initial panels",
                tolerance.max_evaluations,
                points.len() - 1
            ),
        });
    }
    let mut panels = points
        .windows(2)
        .map(|w| panel(&mut f, w[0], w[1]))
        .collect::<Result<Vec<_>, _>>()?;
    let mut evaluations = initial;
    // Running sums, updated as panels are split (a split replaces one panel's terms).
    let mut value = panels
        .iter()
        .skip(1)
        .fold(panels[0].value.clone(), |sum, p| sum + &p.value);
    let mut error: f64 = panels.iter().map(|p| p.error).sum();
    loop {
        let target = tolerance.absolute.max(tolerance.relative * value.norm());
        if error <= target {
            // The final value summed afresh (no drift from the running updates).
            let value = panels
                .iter()
                .skip(1)
                .fold(panels[0].value.clone(), |sum, p| sum + &p.value);
            let error = panels.iter().map(|p| p.error).sum();
            return Ok(Integral {
                value,
                error,
                evaluations,
            });
        }
        let worst = (0..panels.len())
            .max_by(|&i, &j| panels[i].error.total_cmp(&panels[j].error).then(j.cmp(&i)))
            .expect("at least one panel");
        let (a, b) = (panels[worst].a, panels[worst].b);
        let middle = (a + b) / 2.0;
        let unsplittable = !(a < middle && middle < b);
        if unsplittable || evaluations + 2 * PANEL_EVALUATIONS > tolerance.max_evaluations {
            return Err(LyapunovError::QuadratureBudget {
                evaluations,
                estimate: error,
                tolerance: target,
            });
        }
        let left = panel(&mut f, a, middle)?;
        let right = panel(&mut f, middle, b)?;
        evaluations += 2 * PANEL_EVALUATIONS;
        value += &left.value + &right.value - &panels[worst].value;
        error += left.error + right.error - panels[worst].error;
        panels[worst] = left;
        panels.insert(worst + 1, right);
    }
}
