//! Commands that have no sampled-data route refuse `control.delay_model: sampled` (exit 2)
//! instead of silently using the model's continuous Padé(2) companion: the sampled loop's
//! verdict, margins and nonlinear run are in `analyze`, `margins` and `simulate`; its
//! response statistics at sample instants (RESPONSE.md §7(b), Van Loan) are not built.

use super::error::CliError;
use crate::model::control_case::DelayModel;
use crate::model::Case;

/// Err (naming the field) when `case` has an enabled sampled-data loop.
pub fn refuse_sampled(case: &Case, command: &str) -> Result<(), CliError> {
    let sampled = case
        .control
        .as_ref()
        .is_some_and(|c| c.enabled && c.delay_model == DelayModel::Sampled);
    if sampled {
        return Err(CliError::BadArgument(format!(
            "control.delay_model: `sampled` is not available in `{command}` (only analyze, margins and simulate run the sampled-data loop; {command} would use its continuous Padé(2) companion at τ_L + T_s); set control.delay_model=pade for that"
        )));
    }
    Ok(())
}
