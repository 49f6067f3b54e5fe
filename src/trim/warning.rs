//! Validity warnings: a result computed correctly by the model, at a point where the
//! model, or the hardware it describes, no longer holds. Each has a machine-readable
//! `kind` (JSON `{"kind": "overload", "message": "…"}`) and a message with the numbers;
//! they are printed in the text reports and written into every JSON report.
//!
//! | kind | when |
//! |---|---|
//! | `fin_stalled` | a fin's angle of attack is past its stall angle (the lift is flat there) |
//! | `fin_reversed_flow` | a fin sees the flow from behind (\|α\| > 90°, simulation only) |
//! | `slack_element` | an element's tension is ≤ 0 (the tension-only law is at its kink) |
//! | `blow_down` | the tether line is more than 60° from the vertical |
//! | `overload` | the largest tension exceeds the break strength (safety factor < 1) |
//! | `strain_limit` | an element's strain exceeds `tether.strain_limit` (the linear elastic law ends) |

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WarningKind {
    FinStalled,
    FinReversedFlow,
    SlackElement,
    BlowDown,
    Overload,
    StrainLimit,
}

impl WarningKind {
    /// The JSON spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::FinStalled => "fin_stalled",
            Self::FinReversedFlow => "fin_reversed_flow",
            Self::SlackElement => "slack_element",
            Self::BlowDown => "blow_down",
            Self::Overload => "overload",
            Self::StrainLimit => "strain_limit",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ValidityWarning {
    pub kind: WarningKind,
    pub message: String,
}

impl ValidityWarning {
    pub fn new(kind: WarningKind, message: impl Into<String>) -> Self {
        Self {
            kind,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for ValidityWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}
