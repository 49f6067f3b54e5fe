//! The filter part of the modal route: the block structure of `A_a = [[A, M], [0, F]]` (F block
//! diagonal in the caller's blocks, zero below the mechanical rows), and the filter covariance
//! `F P_ξξ + P_ξξ Fᵀ + B_ξ B_ξᵀ = 0` solved block pair by block pair.
//!
//! F is never diagonalized: a block may be defective (Dryden's `(1 + τs)²` is a Jordan block).
//! A pair (a, b) solves `F_a X + X F_bᵀ = −(B_ξB_ξᵀ)_ab` by its Kronecker form, at most
//! `MAX_FILTER_BLOCK²` unknowns; a pair whose forcing is exactly zero has X = 0 (the solution is
//! unique when F_a and −F_b share no eigenvalue) and is skipped, so independent stations cost
//! only their diagonal pairs.

use std::ops::Range;

use nalgebra::DMatrix;

use super::error::LyapunovError;
use super::kronecker::sylvester;

/// The largest filter block (states): the Kronecker solve of a pair has its square unknowns.
pub const MAX_FILTER_BLOCK: usize = 8;

/// The blocks cover `n..total` in order without gaps, each 1..=[`MAX_FILTER_BLOCK`] states;
/// `a_aug`'s entries in the filter rows outside the row's own block (the mechanical columns
/// and the other blocks) are exactly zero.
pub fn check_blocks(a_aug: &DMatrix<f64>, n: usize, blocks: &[Range<usize>]) -> Result<(), LyapunovError> {
    let total = a_aug.nrows();
    let mut next = n;
    for (index, block) in blocks.iter().enumerate() {
        let rule = if block.start != next {
            Some(format!(
                "block {index} = {block:?} must start at {next} (the blocks cover {n}..{total} in order)"
            ))
        } else if block.is_empty() || block.len() > MAX_FILTER_BLOCK {
            Some(format!(
                "block {index} = {block:?} must hold 1 to {MAX_FILTER_BLOCK} states"
            ))
        } else if block.end > total {
            Some(format!("block {index} = {block:?} ends beyond the {total} states"))
        } else {
            None
        };
        if let Some(rule) = rule {
            return Err(LyapunovError::InvalidInput {
                name: "filter_blocks",
                rule,
            });
        }
        next = block.end;
    }
    if next != total {
        return Err(LyapunovError::InvalidInput {
            name: "filter_blocks",
            rule: format!("the blocks end at {next}, they must cover {n}..{total}"),
        });
    }
    for block in blocks {
        for row in block.clone() {
            for column in (0..total).filter(|c| !block.contains(c)) {
                let value = a_aug[(row, column)];
                if value != 0.0 {
                    return Err(LyapunovError::OutsideBlocks { row, column, value });
                }
            }
        }
    }
    Ok(())
}

/// P_ξξ (m×m, symmetric) from F's blocks (`a_aug`'s diagonal blocks in `blocks`, absolute
/// indices, offset `n`) and the filter forcing `G = B_ξ B_ξᵀ` (m×m).
pub fn filter_covariance(
    a_aug: &DMatrix<f64>,
    n: usize,
    blocks: &[Range<usize>],
    g: &DMatrix<f64>,
) -> Result<DMatrix<f64>, LyapunovError> {
    let m = g.nrows();
    let mut p = DMatrix::<f64>::zeros(m, m);
    let block_of = |b: &Range<usize>| a_aug.view((b.start, b.start), (b.len(), b.len())).clone_owned();
    for (ia, a) in blocks.iter().enumerate() {
        let fa = block_of(a);
        for (ib, b) in blocks.iter().enumerate().skip(ia) {
            let forcing = g.view((a.start - n, b.start - n), (a.len(), b.len())).clone_owned();
            if forcing.iter().all(|&v| v == 0.0) {
                continue;
            }
            let fb = block_of(b);
            let x = sylvester(&fa, &fb, &(-forcing)).ok_or(LyapunovError::SingularPair {
                what: "the filter block pair's Sylvester equation F_a X + X F_bᵀ = −G_ab",
                first: ia,
                second: ib,
            })?;
            p.view_mut((a.start - n, b.start - n), (a.len(), b.len())).copy_from(&x);
            if ia != ib {
                p.view_mut((b.start - n, a.start - n), (b.len(), a.len()))
                    .copy_from(&x.transpose());
            }
        }
    }
    Ok((&p + p.transpose()) * 0.5)
}
