//! The case's `turbulence` section (RESPONSE.md sections 2–3, 9): what a user writes to get
//! a gust response, with its defaults. Every field is overridable with `--set`
//! (`--set turbulence.intensity=0.1`).
//!
//! ```json
//! "turbulence": {
//!   "spectrum": "dryden",          // dryden (default) | von_karman | kaimal_iec
//!   "intensity": 0.08,             // I_u = σ_u/U(h) [-]
//!   "scale_lengths": "mil",        // "mil" (MIL-F-8785C height rule) or [L_u, L_v, L_w] [m]
//!   "stations": ["aerostat", "payload"],   // + "elements" (every line element's midpoint)
//!   "coherence": "none",           // none | full | frequency (IEC exponential; frequency route only)
//!   "duration": 80.0,              // T of the expected maxima [s]
//!   "maxima_records": 200,         // records of the linear Monte Carlo of the maxima
//!   "maxima_seed": 1,              // its seed
//!   "gust_inertia": false          // Froude–Krylov + added mass (ρV I + M_A) ġ at body stations
//! }
//! ```
//!
//! Defaults [choices of RESPONSE.md]: Dryden (rational, height-dependent, valid below
//! 1000 ft); I_u = 0.08 (section 3.1); stations: the aerostat, and P for a network
//! (section 2); coherence `none` (independent stations); T = 80 s (chapter 4 of the thesis).
//! Explicit scale lengths are in MIL-F-8785C notation (L_v = L_u for von Kármán) and apply
//! to every station; the height rule takes each station's trim height.
//!
//! `gust_inertia` (default off [choice of RESPONSE.md section 2]; the thesis' model has
//! none): the Froude–Krylov force and the added mass on the relative acceleration
//! (Morison), `F = (ρV I + M_A) ġ` at the c.m. of each body station — the aerostat, and P
//! only with its added-mass option; element stations get none. It is linear only (the
//! response's augmented system): `simulate --turbulence` refuses it.

use serde::{Deserialize, Serialize};

use super::error::Problem;
use super::turbulence::spectrum::SpectrumKind;
use crate::format::fmt_num;
use crate::settings::Rules;

/// The largest turbulence intensity accepted [-]: frozen turbulence needs σ/U ≪ 1
/// (RESPONSE.md section 3.1); beyond 0.5 the linear model about the mean wind means nothing.
pub const MAX_INTENSITY: f64 = 0.5;

/// The longest expected-maximum duration [s] (a day): beyond it the Gaussian extreme-value
/// estimate is far outside anything the model is used for.
pub const MAX_DURATION: f64 = 86_400.0;

/// The longest explicit scale length [m] (100 km, far above any atmospheric scale).
pub const MAX_SCALE_LENGTH: f64 = 1e5;

/// Where the gusts act.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum StationKind {
    /// The aerostat's c.m. (always wise: it carries most of the drag).
    Aerostat,
    /// The payload P of a network.
    Payload,
    /// Every line element's midpoint (the thesis put wind on every element).
    Elements,
}

impl StationKind {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Aerostat => "aerostat",
            Self::Payload => "payload",
            Self::Elements => "elements",
        }
    }
}

/// How the stations' gusts are correlated (RESPONSE.md section 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Coherence {
    /// Independent noise per station.
    None,
    /// One noise vector drives every station's own filter.
    Full,
    /// IEC 61400-1 exponential coherence: frequency route only.
    #[serde(alias = "iec")]
    Frequency,
}

impl Coherence {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Full => "full",
            Self::Frequency => "frequency",
        }
    }
}

/// The scale lengths.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ScaleLengths {
    /// `"mil"`: the height rule of the spectrum's standard at each station's trim height.
    Rule(ScaleRule),
    /// [L_u, L_v, L_w] [m] for every station.
    Given([f64; 3]),
}

impl<'de> Deserialize<'de> for ScaleLengths {
    /// `"mil"` or three lengths; anything else is refused with what was expected (not
    /// serde's "did not match any variant").
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let value = serde_json::Value::deserialize(d)?;
        if value.as_str() == Some("mil") {
            return Ok(Self::Rule(ScaleRule::Mil));
        }
        serde_json::from_value::<[f64; 3]>(value.clone())
            .map(Self::Given)
            .map_err(|_| {
                serde::de::Error::custom(format!(
                    "expected \"mil\" (the height rule) or three lengths [L_u, L_v, L_w] in m, got {}",
                    crate::model::error::clip(&value.to_string())
                ))
            })
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScaleRule {
    /// MIL-F-8785C (Dryden, von Kármán), IEC 61400-1 for `kaimal_iec`.
    Mil,
}

fn default_intensity() -> f64 {
    0.08
}

fn default_scales() -> ScaleLengths {
    ScaleLengths::Rule(ScaleRule::Mil)
}

fn default_coherence() -> Coherence {
    Coherence::None
}

fn default_duration() -> f64 {
    80.0
}

fn default_records() -> usize {
    200
}

fn default_seed() -> u64 {
    1
}

/// The most Monte Carlo records of the maxima.
pub const MAX_RECORDS: usize = 5000;

/// The `turbulence` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TurbulenceSpec {
    #[serde(default)]
    pub spectrum: SpectrumKind,
    /// I_u [-] (default 0.08).
    #[serde(default = "default_intensity")]
    pub intensity: f64,
    #[serde(default = "default_scales")]
    pub scale_lengths: ScaleLengths,
    /// Default (absent): the aerostat and, in a network, the payload. A list, or one string
    /// of comma-separated names (`--set turbulence.stations=aerostat,elements`).
    #[serde(default, deserialize_with = "stations_list", skip_serializing_if = "Option::is_none")]
    pub stations: Option<Vec<StationKind>>,
    #[serde(default = "default_coherence")]
    pub coherence: Coherence,
    /// T of the expected maxima [s] (default 80).
    #[serde(default = "default_duration")]
    pub duration: f64,
    /// Records of the linear Monte Carlo of the maxima (default 200 [choice of section 9]).
    #[serde(default = "default_records")]
    pub maxima_records: usize,
    /// Its seed (default 1): the same seed gives the same maxima on any machine.
    #[serde(default = "default_seed")]
    pub maxima_seed: u64,
    /// Gust inertia, `(ρV I + M_A) ġ` at the body stations (default false).
    #[serde(default)]
    pub gust_inertia: bool,
}

impl Default for TurbulenceSpec {
    fn default() -> Self {
        Self {
            spectrum: SpectrumKind::default(),
            intensity: default_intensity(),
            scale_lengths: default_scales(),
            stations: None,
            coherence: default_coherence(),
            duration: default_duration(),
            maxima_records: default_records(),
            maxima_seed: default_seed(),
            gust_inertia: false,
        }
    }
}

/// `stations` as a list of names or one comma-separated string.
fn stations_list<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Vec<StationKind>>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Form {
        List(Vec<StationKind>),
        Text(String),
    }
    let parse = |name: &str| -> Result<StationKind, D::Error> {
        serde_json::from_value(serde_json::Value::String(name.trim().to_string())).map_err(|_| {
            serde::de::Error::custom(format!(
                "unknown station `{}`: expected `aerostat`, `payload` or `elements`",
                name.trim()
            ))
        })
    };
    match Form::deserialize(d).map_err(|_| {
        serde::de::Error::custom("expected a list of `aerostat`, `payload`, `elements` (or one comma-separated string)")
    })? {
        Form::List(l) => Ok(Some(l)),
        Form::Text(t) if t.trim().is_empty() => Ok(Some(vec![])),
        Form::Text(t) => t.split(',').map(parse).collect::<Result<Vec<_>, _>>().map(Some),
    }
}

impl TurbulenceSpec {
    /// The stations, the default resolved: the aerostat, and the payload of a network.
    pub fn stations(&self, network: bool) -> Vec<StationKind> {
        match &self.stations {
            Some(s) => s.clone(),
            None if network => vec![StationKind::Aerostat, StationKind::Payload],
            None => vec![StationKind::Aerostat],
        }
    }
}

/// The section's problems, each naming its field (`turbulence.intensity`); `network`: the
/// case is a network (it has a payload).
pub fn problems(t: &TurbulenceSpec, network: bool, c: &mut Rules<Problem>) {
    let at = |k: &str| format!("turbulence.{k}");
    if c.finite(&at("intensity"), t.intensity) && !(0.0..=MAX_INTENSITY).contains(&t.intensity) {
        c.fail(
            &at("intensity"),
            format!(
                "must be in [0, {}] (σ_u/U; frozen turbulence needs σ/U ≪ 1), got {}",
                fmt_num(MAX_INTENSITY),
                fmt_num(t.intensity)
            ),
        );
    }
    if c.finite(&at("duration"), t.duration) && !(t.duration > 0.0 && t.duration <= MAX_DURATION) {
        c.fail(
            &at("duration"),
            format!(
                "must be in (0, {}] s, got {}",
                fmt_num(MAX_DURATION),
                fmt_num(t.duration)
            ),
        );
    }
    if let ScaleLengths::Given(l) = &t.scale_lengths {
        for (k, v) in l.iter().enumerate() {
            let field = format!("turbulence.scale_lengths.{k}");
            if c.finite(&field, *v) && !(*v > 0.0 && *v <= MAX_SCALE_LENGTH) {
                c.fail(
                    &field,
                    format!("must be in (0, {}] m, got {}", fmt_num(MAX_SCALE_LENGTH), fmt_num(*v)),
                );
            }
        }
    }
    if t.maxima_records == 0 || t.maxima_records > MAX_RECORDS {
        c.fail(
            &at("maxima_records"),
            format!("must be in 1..={MAX_RECORDS}, got {}", t.maxima_records),
        );
    }
    let stations = t.stations(network);
    if stations.is_empty() {
        c.fail(
            &at("stations"),
            "must name at least one of `aerostat`, `payload`, `elements`",
        );
    }
    let mut seen = stations.clone();
    seen.sort();
    if seen.windows(2).any(|w| w[0] == w[1]) {
        c.fail(&at("stations"), "names a station twice");
    }
    if !network && stations.contains(&StationKind::Payload) {
        c.fail(
            &at("stations"),
            "`payload`: a single-tether case has no payload (use `aerostat`, `elements`)",
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> Result<TurbulenceSpec, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }

    /// The defaults of RESPONSE.md (Dryden, I_u = 0.08, MIL scales, coherence none, 80 s),
    /// and the two forms of `stations` and `scale_lengths`.
    #[test]
    fn defaults_and_forms() {
        let t = parse("{}").unwrap();
        assert_eq!(t, TurbulenceSpec::default());
        assert_eq!((t.intensity, t.duration, t.coherence), (0.08, 80.0, Coherence::None));
        assert!(!t.gust_inertia, "gust inertia is off by default");
        assert!(parse(r#"{"gust_inertia": true}"#).unwrap().gust_inertia);
        let e = parse(r#"{"gust_inertia": "yes"}"#).unwrap_err();
        assert!(e.contains("boolean"), "{e}");
        assert_eq!(t.stations(true), vec![StationKind::Aerostat, StationKind::Payload]);
        assert_eq!(t.stations(false), vec![StationKind::Aerostat]);
        let t = parse(r#"{"stations": "aerostat, elements", "scale_lengths": [300, 300, 150]}"#).unwrap();
        assert_eq!(t.stations(false), vec![StationKind::Aerostat, StationKind::Elements]);
        assert_eq!(t.scale_lengths, ScaleLengths::Given([300.0, 300.0, 150.0]));
        assert_eq!(
            parse(r#"{"coherence": "iec"}"#).unwrap().coherence,
            Coherence::Frequency
        );
    }

    /// Refusals name what was expected.
    #[test]
    fn refusals_say_what_was_expected() {
        let e = parse(r#"{"scale_lengths": "abc"}"#).unwrap_err();
        assert!(e.contains("\"mil\"") && e.contains("three lengths"), "{e}");
        let e = parse(r#"{"scale_lengths": [1, 2]}"#).unwrap_err();
        assert!(e.contains("three lengths"), "{e}");
        let e = parse(r#"{"stations": "aerostat,mast"}"#).unwrap_err();
        assert!(e.contains("unknown station `mast`"), "{e}");
        let mut c = Rules::<Problem>::new();
        let t = TurbulenceSpec {
            intensity: 0.9,
            stations: Some(vec![StationKind::Payload]),
            ..TurbulenceSpec::default()
        };
        problems(&t, false, &mut c);
        let fields: Vec<String> = c.problems.iter().map(|p| p.field.clone()).collect();
        assert!(fields.contains(&"turbulence.intensity".to_string()), "{fields:?}");
        assert!(fields.contains(&"turbulence.stations".to_string()), "{fields:?}");
    }
}
