//! k×k×k replicas of a periodic pack: the same structure at k³ times the grains (the size
//! rows of `cempack bench`, the 32 000-grain solver tests).

use crate::pack::{Contact, Pack};

/// Replicate a periodic pack k×k×k (contacts keep their branch vectors).
pub fn replicate(p: &Pack, k: usize) -> Pack {
    let n = p.n();
    let l = p.cell;
    let big = l * k as f64;
    let copies: Vec<[usize; 3]> = (0..k * k * k)
        .map(|c| [c % k, (c / k) % k, c / (k * k)])
        .collect();
    let mut positions = Vec::with_capacity(n * copies.len());
    for c in &copies {
        for x in &p.positions {
            positions.push([0, 1, 2].map(|a| x[a] + c[a] as f64 * l));
        }
    }
    let mut contacts = Vec::with_capacity(p.contacts.len() * copies.len());
    for ci in 0..copies.len() {
        for ct in &p.contacts {
            let (i, j) = (ct.i as usize, ct.j as usize);
            let r = p.branch(i, j);
            let pi = positions[ci * n + i];
            let cj = [0, 1, 2].map(|a| {
                let target = (pi[a] + r[a]).rem_euclid(big);
                (((target - p.positions[j][a]) / l).round() as isize).rem_euclid(k as isize)
                    as usize
            });
            let cj = cj[0] + k * (cj[1] + k * cj[2]);
            let (a, b) = (ci * n + i, cj * n + j);
            contacts.push(Contact {
                i: a.min(b) as u32,
                j: a.max(b) as u32,
                ..*ct
            });
        }
    }
    contacts.sort_by_key(|c| (c.i, c.j));
    Pack {
        cell: big,
        positions,
        contacts,
        meta: p.meta.clone(),
    }
}
