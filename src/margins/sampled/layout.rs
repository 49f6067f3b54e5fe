//! The named entries of the sampled-data loop's state s_k (RESPONSE.md section 7(b)), at the
//! sample instant t_k = k T_s, in this order:
//! - `plant`: the mechanical deviations δx (the plant's layout, its units);
//! - `payout<j>`: δΔL_j(t_k) [m], winch j's pay-out. With the speed command the ramp of
//!   period k−1 ends exactly at the previous command, ΔL_j(t_k) = ΔL^cmd_{j,k−1}, so this one
//!   entry is also the "previous command" (keeping both would add an exact z = 1: the
//!   conserved offset ΔL_k − ΔL^cmd_{k−1} of a winch that lost its reference, not a mode of
//!   the loop);
//! - `control.int<j>` [m·s]: z_j (only when k_i ≠ 0, as in the continuous layout);
//! - `control.register<j>.e<i>` [m], i = 1 … d: the measured error e_{j,k−i} (the latency's
//!   shift register; d = round(τ_L/T_s));
//! - `control.previous<j>` [m]: the previous delayed error ẽ_{j,k−1} of the backward
//!   difference (only when k_d ≠ 0).
//!
//! Every offset is built here from the controller's winches; nothing else does index
//! arithmetic on the discrete state.

/// What an entry belongs to (for naming a discrete mode by its dominant group).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    Mechanical,
    Payout,
    Controller,
}

impl Group {
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Mechanical => "mechanical",
            Self::Payout => "payout",
            Self::Controller => "controller",
        }
    }
}

/// The discrete state's layout (module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct DiscreteLayout {
    /// Number of plant (mechanical) entries, at offsets 0 … plant − 1.
    pub plant: usize,
    /// Per winch: its pay-out's offset.
    pub payout: Vec<usize>,
    /// Per winch: its integrator's offset (None: k_i = 0).
    pub integrator: Option<Vec<usize>>,
    /// `register[i][w]`: the offset of e_{w, k−1−i}, i < d.
    pub register: Vec<Vec<usize>>,
    /// Per winch: ẽ_{k−1}'s offset (None: k_d = 0).
    pub previous: Option<Vec<usize>>,
    /// The name of every entry, in order.
    pub names: Vec<String>,
    /// The group of every entry, in order.
    pub groups: Vec<Group>,
}

impl DiscreteLayout {
    /// The layout for a plant with the entries `plant_names`, the winches numbered
    /// `numbers` (1, 2, 3), `shift` = d register samples, an integrator when `integrator`,
    /// and the previous error when `derivative`.
    pub fn new(plant_names: Vec<String>, numbers: &[usize], shift: usize, integrator: bool, derivative: bool) -> Self {
        let plant = plant_names.len();
        let mut groups = vec![Group::Mechanical; plant];
        let mut names = plant_names;
        let mut add = |names: &mut Vec<String>, group: Group, per_winch: &dyn Fn(usize) -> String| -> Vec<usize> {
            numbers
                .iter()
                .map(|&j| {
                    names.push(per_winch(j));
                    groups.push(group);
                    names.len() - 1
                })
                .collect()
        };
        let payout = add(&mut names, Group::Payout, &|j| format!("payout{j}"));
        let integrator = integrator.then(|| add(&mut names, Group::Controller, &|j| format!("control.int{j}")));
        let register = (1..=shift)
            .map(|i| add(&mut names, Group::Controller, &|j| format!("control.register{j}.e{i}")))
            .collect();
        let previous = derivative.then(|| add(&mut names, Group::Controller, &|j| format!("control.previous{j}")));
        Self {
            plant,
            payout,
            integrator,
            register,
            previous,
            names,
            groups,
        }
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// d, the register's length in samples.
    pub fn shift(&self) -> usize {
        self.register.len()
    }

    /// Number of winches.
    pub fn winches(&self) -> usize {
        self.payout.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_are_named_in_order() {
        let l = DiscreteLayout::new(vec!["a".into(), "b".into()], &[1, 2, 3], 2, true, true);
        assert_eq!(l.len(), 2 + 3 + 3 + 6 + 3);
        assert_eq!(l.payout, vec![2, 3, 4]);
        assert_eq!(l.integrator, Some(vec![5, 6, 7]));
        assert_eq!(l.register[1], vec![11, 12, 13]);
        assert_eq!(l.names[12], "control.register2.e2");
        assert_eq!(l.previous, Some(vec![14, 15, 16]));
        assert_eq!(l.groups[3], Group::Payout);
        let bare = DiscreteLayout::new(vec!["a".into()], &[1, 2, 3], 0, false, false);
        assert_eq!(bare.len(), 4);
        assert!(bare.integrator.is_none() && bare.previous.is_none() && bare.shift() == 0);
    }
}
