//! Minimum-cost assignment (Hungarian method, Kuhn–Munkres with potentials, O(n³)) and
//! the rectangular "match or leave unmatched" problem built on it.

/// Column assigned to each row of a square cost matrix, minimising the total cost.
pub fn hungarian(cost: &[Vec<f64>]) -> Vec<usize> {
    let n = cost.len();
    if n == 0 {
        return vec![];
    }
    // 1-based arrays of the classic formulation; p[j] = row matched to column j.
    let mut u = vec![0.0; n + 1];
    let mut v = vec![0.0; n + 1];
    let mut p = vec![0usize; n + 1];
    let mut way = vec![0usize; n + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![f64::INFINITY; n + 1];
        let mut used = vec![false; n + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = f64::INFINITY;
            let mut j1 = 0;
            for j in 1..=n {
                if !used[j] {
                    let cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=n {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut row_to_col = vec![0; n];
    for j in 1..=n {
        if p[j] > 0 {
            row_to_col[p[j] - 1] = j - 1;
        }
    }
    row_to_col
}

/// Match rows to columns of an n×m cost matrix, leaving a row or column unmatched when
/// pairing it would cost `unmatched_cost` or more. Returns, per row, its column or None.
///
/// Pairs at or above `unmatched_cost` are inadmissible (never chosen, not even where two
/// unmatched ends would cost more), so the problem splits into the connected components of
/// the admissible pairs, each solved exactly by [`hungarian`] with a dummy row per column
/// and a dummy column per row (cost `unmatched_cost`). Components keep large sweeps cheap:
/// modes far apart in frequency never share one.
pub fn match_or_leave(cost: &[Vec<f64>], columns: usize, unmatched_cost: f64) -> Vec<Option<usize>> {
    let n = cost.len();
    let m = columns;
    // Union-find over rows 0..n and columns n..n+m.
    let mut parent: Vec<usize> = (0..n + m).collect();
    fn find(parent: &mut [usize], mut x: usize) -> usize {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    }
    for (i, row) in cost.iter().enumerate() {
        for (j, &c) in row.iter().enumerate() {
            if c < unmatched_cost {
                let (a, b) = (find(&mut parent, i), find(&mut parent, n + j));
                parent[a] = b;
            }
        }
    }
    let mut components: Vec<(Vec<usize>, Vec<usize>)> = vec![];
    let mut index_of: Vec<Option<usize>> = vec![None; n + m];
    for k in 0..n + m {
        let root = find(&mut parent, k);
        let c = *index_of[root].get_or_insert_with(|| {
            components.push((vec![], vec![]));
            components.len() - 1
        });
        if k < n {
            components[c].0.push(k);
        } else {
            components[c].1.push(k - n);
        }
    }
    let inadmissible = 2.0 * unmatched_cost.abs() + 1.0;
    let mut result = vec![None; n];
    for (rows, cols) in components.iter().filter(|(r, c)| !r.is_empty() && !c.is_empty()) {
        let (cn, cm) = (rows.len(), cols.len());
        let size = cn + cm;
        let square: Vec<Vec<f64>> = (0..size)
            .map(|a| {
                (0..size)
                    .map(|b| match (a < cn, b < cm) {
                        (true, true) => {
                            let c = cost[rows[a]][cols[b]];
                            if c < unmatched_cost {
                                c
                            } else {
                                inadmissible
                            }
                        }
                        (false, false) => 0.0,
                        _ => unmatched_cost,
                    })
                    .collect()
            })
            .collect();
        let assignment = hungarian(&square);
        for (a, &row) in rows.iter().enumerate() {
            let b = assignment[a];
            if b < cm && cost[row][cols[b]] < unmatched_cost {
                result[row] = Some(cols[b]);
            }
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    fn total(cost: &[Vec<f64>], a: &[usize]) -> f64 {
        a.iter().enumerate().map(|(i, &j)| cost[i][j]).sum()
    }

    #[test]
    fn finds_the_optimum_where_greedy_fails() {
        // Greedy on row 0 takes column 0 (cost 1) and forces 100 on row 1; optimum is 2 + 2.
        let cost = vec![vec![1.0, 2.0], vec![2.0, 100.0]];
        let a = hungarian(&cost);
        assert_eq!(a, vec![1, 0]);
        assert_eq!(total(&cost, &a), 4.0);
    }

    #[test]
    fn matches_brute_force_on_a_4x4() {
        let cost: Vec<Vec<f64>> = (0..4)
            .map(|i| {
                (0..4)
                    .map(|j| ((i * 7 + j * 13) % 11) as f64 + 0.1 * (i as f64 - j as f64).abs())
                    .collect()
            })
            .collect();
        let best = hungarian(&cost);
        let mut perm = [0, 1, 2, 3];
        let mut min = f64::INFINITY;
        // Heap's algorithm over all 24 permutations.
        fn permute(k: usize, p: &mut [usize; 4], cost: &[Vec<f64>], min: &mut f64) {
            if k == 1 {
                *min = min.min(p.iter().enumerate().map(|(i, &j)| cost[i][j]).sum());
                return;
            }
            for i in 0..k {
                permute(k - 1, p, cost, min);
                if k % 2 == 0 {
                    p.swap(i, k - 1)
                } else {
                    p.swap(0, k - 1)
                }
            }
        }
        permute(4, &mut perm, &cost, &mut min);
        assert!((total(&cost, &best) - min).abs() < 1e-12);
    }

    /// Two unmatched ends cost 2T; an inadmissible pair (cost ≥ T) must still not be taken.
    #[test]
    fn never_pairs_inadmissible_modes() {
        let cost = vec![vec![1.5]];
        assert_eq!(match_or_leave(&cost, 1, 1.0), vec![None]);
        // Components are solved independently but still optimally.
        let cost = vec![vec![0.1, 9.0, 9.0], vec![0.2, 0.3, 9.0], vec![9.0, 9.0, 0.05]];
        assert_eq!(match_or_leave(&cost, 3, 1.0), vec![Some(0), Some(1), Some(2)]);
    }

    #[test]
    fn leaves_expensive_pairs_unmatched() {
        let cost = vec![vec![0.1, 5.0], vec![5.0, 5.0], vec![5.0, 0.2]];
        let m = match_or_leave(&cost, 2, 1.0);
        assert_eq!(m, vec![Some(0), None, Some(1)]);
    }
}
