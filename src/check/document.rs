//! The JSON output of `aerostab check --json FILE` (format 3):
//!
//! ```json
//! {
//!   "tool": "aerostab check",
//!   "format": 3,
//!   "inputs": [{"case": "baseline",              // one per case file, in the order read
//!               "provenance": {"case_file": "cases/baseline.json",   // crate::model::Provenance,
//!                              "case_fnv1a64": "<16 hex digits>",     // as in every report
//!                              "overrides": [{"key": "tether.length", "value": "100"}]}}],
//!   "fail_on_unstable": false,
//!   "summary": {"total": 66, "passed": 65, "failed": 1,
//!               "failing": [{"case": "baseline", "check": "…", "reason": "…"}]},
//!   "results": [{
//!     "case": "baseline",
//!     "check": "longitudinal pendulum τ_n [s] at U = 1 m/s",
//!     "kind": "reference",                       // reference | analytic | decided | no_unstable | min_zeta | invalid
//!     "expected": 44.4, "got": 45.7, "unit": "s", // null where the check has none
//!     "deviation": {"value": 2.9, "kind": "relative", "unit": "%"},  // in the tolerance's kind and unit
//!     "tolerance": {"value": 5.0, "kind": "relative", "unit": "%"},  // absolute: the quantity's unit
//!     "passed": true,
//!     "resolved": true,                          // reference/analytic with the mode found: false
//!                                                // when the element count does not resolve it
//!     "reason": null,                            // why it failed
//!     "source": "Lambert 2002, Table 3.2 …", "note": "…",
//!     // stability checks only:
//!     "over": {"from": 4.0, "to": 20.0, "step": 0.5, "analysed": 33, "speeds": 33},
//!     "unstable_ranges": [{"block": "lateral", "mode": "pendulum", "from": 3.38, "to": 17.27}],
//!     "warnings": [{"kind": "overload",           // as a validity warning's kind
//!                   "message": "overload at U = 57 … 100 m/s (44 speeds): …"}]
//!   }]
//! }
//! ```
//!
//! For `min_zeta`, `expected` is the bound, `got` the smallest least-damped resolved ζ over
//! the range and `deviation` the margin got − bound (absolute, unit `-`); `tolerance` is
//! null. `unstable_ranges` and `warnings` are left out when empty, `over` outside
//! stability checks.

use serde::Serialize;

use super::result::CheckResult;
use crate::model::Provenance;

/// One case file as read.
#[derive(Debug, Clone, Serialize)]
pub struct Input {
    /// The case's `name`.
    pub case: String,
    /// The file, its hash and every `--set` applied to it — the record every report has.
    pub provenance: Provenance,
}

#[derive(Debug, Clone, Serialize)]
pub struct Failing {
    pub case: String,
    pub check: String,
    pub reason: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub total: usize,
    pub passed: usize,
    pub failed: usize,
    pub failing: Vec<Failing>,
}

impl Summary {
    pub fn of(results: &[CheckResult]) -> Self {
        let failing: Vec<Failing> = results
            .iter()
            .filter(|r| !r.passed)
            .map(|r| Failing {
                case: r.case.clone(),
                check: r.check.clone(),
                reason: r.reason.clone(),
            })
            .collect();
        Self {
            total: results.len(),
            passed: results.len() - failing.len(),
            failed: failing.len(),
            failing,
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct CheckDocument<'a> {
    pub tool: &'static str,
    pub format: u32,
    pub inputs: &'a [Input],
    pub fail_on_unstable: bool,
    pub summary: Summary,
    pub results: &'a [CheckResult],
}

impl<'a> CheckDocument<'a> {
    pub fn new(inputs: &'a [Input], fail_on_unstable: bool, results: &'a [CheckResult]) -> Self {
        Self {
            tool: "aerostab check",
            format: 3,
            inputs,
            fail_on_unstable,
            summary: Summary::of(results),
            results,
        }
    }

    /// Pretty JSON; a non-finite number would be written as `null` by serde_json, so none
    /// may reach here: every value is checked finite where it is computed.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("check results serialize")
    }
}
