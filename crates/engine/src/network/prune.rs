//! Removal of rattlers and islands (paper section 3.2; docs/bond-model.md).
//!
//! Rule: repeatedly remove every grain with fewer than 2 bonds (a grain held by one bond
//! cannot carry load), then keep only the largest connected cluster (an "island" of
//! reconnected rattlers does not contribute to the macroscopic elasticity). The removed
//! fraction is x₁ for a cemented network and x₀ for the contact network before cementation.

/// Grains kept after pruning the graph of `n` grains with undirected `edges` (i, j).
///
/// Step 1: peel grains of degree < 2 until none is left. Step 2: among the surviving grains,
/// keep the largest connected component (ties: the one holding the lowest grain index).
/// No grain of that component can have degree < 2 after step 2, because removing other
/// components does not change its neighbours.
pub fn prune(n: usize, edges: &[(u32, u32)]) -> Vec<bool> {
    let (start, adj) = csr(n, edges);
    let mut deg: Vec<u32> = (0..n).map(|g| start[g + 1] - start[g]).collect();
    let mut alive = vec![true; n];
    let mut stack: Vec<u32> = (0..n as u32).filter(|&g| deg[g as usize] < 2).collect();
    for &g in &stack {
        alive[g as usize] = false;
    }
    while let Some(g) = stack.pop() {
        for &h in &adj[start[g as usize] as usize..start[g as usize + 1] as usize] {
            let hu = h as usize;
            if alive[hu] {
                deg[hu] -= 1;
                if deg[hu] < 2 {
                    alive[hu] = false;
                    stack.push(h);
                }
            }
        }
    }
    // Largest connected component of the survivors.
    let mut comp = vec![u32::MAX; n];
    let (mut best, mut best_size, mut label) = (u32::MAX, 0usize, 0u32);
    let mut queue = Vec::new();
    for s in 0..n {
        if !alive[s] || comp[s] != u32::MAX {
            continue;
        }
        comp[s] = label;
        queue.clear();
        queue.push(s as u32);
        let mut size = 0;
        while let Some(g) = queue.pop() {
            size += 1;
            for &h in &adj[start[g as usize] as usize..start[g as usize + 1] as usize] {
                let hu = h as usize;
                if alive[hu] && comp[hu] == u32::MAX {
                    comp[hu] = label;
                    queue.push(h);
                }
            }
        }
        if size > best_size {
            best_size = size;
            best = label;
        }
        label += 1;
    }
    (0..n).map(|g| alive[g] && comp[g] == best).collect()
}

/// Compressed adjacency: neighbours of g are `adj[start[g]..start[g+1]]`.
fn csr(n: usize, edges: &[(u32, u32)]) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; n + 1];
    for &(i, j) in edges {
        start[i as usize + 1] += 1;
        start[j as usize + 1] += 1;
    }
    for k in 1..=n {
        start[k] += start[k - 1];
    }
    let mut fill = start.clone();
    let mut adj = vec![0u32; 2 * edges.len()];
    for &(i, j) in edges {
        adj[fill[i as usize] as usize] = j;
        fill[i as usize] += 1;
        adj[fill[j as usize] as usize] = i;
        fill[j as usize] += 1;
    }
    (start, adj)
}

/// Fraction of grains not kept, dimensionless (x₀ or x₁).
pub fn removed_fraction(kept: &[bool]) -> f64 {
    if kept.is_empty() {
        0.0
    } else {
        kept.iter().filter(|&&k| !k).count() as f64 / kept.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dangling_chain_is_peeled_and_an_island_dropped() {
        // Triangle 0-1-2 with tail 2-3-4; square island 5-6-7-8; isolated 9.
        let e = [
            (0, 1),
            (1, 2),
            (0, 2),
            (2, 3),
            (3, 4),
            (5, 6),
            (6, 7),
            (7, 8),
            (5, 8),
        ];
        let k = prune(10, &e);
        // The square (4 grains) is larger than the triangle (3): it is the kept cluster.
        assert_eq!(
            k,
            [
                false, false, false, false, false, true, true, true, true, false
            ]
        );
        assert!((removed_fraction(&k) - 0.6).abs() < 1e-15);
    }

    #[test]
    fn a_ring_is_kept_whole() {
        let e: Vec<(u32, u32)> = (0..6).map(|g| (g, (g + 1) % 6)).collect();
        assert!(prune(6, &e).iter().all(|&k| k));
    }
}
