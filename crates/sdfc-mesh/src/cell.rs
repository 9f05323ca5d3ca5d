//! One cell's corners, edges and faces, and how its crossings group into surface components.
//!
//! Corner `c` sits at offset `(c & 1, c >> 1 & 1, c >> 2 & 1)`. Edge `e` runs along axis
//! `a = e / 4` from the corner whose offsets along the next two axes (`(a + 1) % 3`,
//! `(a + 2) % 3`) are `e & 1` and `e >> 1 & 1`.

use glam::IVec3;

/// No vertex or no component.
pub(crate) const NONE: u32 = u32::MAX;

/// The edge along `axis` with offsets `u`, `v` on the next two axes.
pub(crate) const fn edge(axis: usize, u: usize, v: usize) -> usize {
    axis * 4 + u + 2 * v
}

/// The offset of the start corner of edge `e`.
pub(crate) fn edge_start(e: usize) -> IVec3 {
    let a = e / 4;
    let mut o = IVec3::ZERO;
    o[(a + 1) % 3] = (e & 1) as i32;
    o[(a + 2) % 3] = (e >> 1 & 1) as i32;
    o
}

/// The two corners of edge `e`.
pub(crate) fn edge_corners(e: usize) -> (usize, usize) {
    let s = edge_start(e);
    let mut t = s;
    t[e / 4] = 1;
    (corner(s), corner(t))
}

/// The corner at offset `o`.
pub(crate) fn corner(o: IVec3) -> usize {
    (o.x + 2 * o.y + 4 * o.z) as usize
}

/// The face of normal axis `n` on side `s`: its corners and edges in cyclic order, edge `i`
/// joining corners `i` and `i + 1`.
fn face(n: usize, s: usize) -> ([usize; 4], [usize; 4]) {
    let (p, q) = ((n + 1) % 3, (n + 2) % 3);
    let at = |op: i32, oq: i32| {
        let mut o = IVec3::ZERO;
        o[n] = s as i32;
        o[p] = op;
        o[q] = oq;
        corner(o)
    };
    (
        [at(0, 0), at(1, 0), at(1, 1), at(0, 1)],
        [edge(p, 0, s), edge(q, s, 1), edge(p, 1, s), edge(q, s, 0)],
    )
}

/// The surface components of a cell whose corners inside are the bits of `mask`: for each
/// edge the component its crossing belongs to (or [`NONE`]), and how many there are.
/// `centre_inside(n, s)` says whether the centre of face (`n`, `s`) is inside; it is asked
/// only for faces whose corners alternate, so both cells sharing such a face agree.
pub(crate) fn components(
    mask: u8,
    mut centre_inside: impl FnMut(usize, usize) -> bool,
) -> ([u32; 12], u32) {
    let is_in = |c: usize| mask >> c & 1 == 1;
    let mut parent: [usize; 12] = std::array::from_fn(|i| i);
    fn find(parent: &mut [usize; 12], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut union = |a: usize, b: usize| {
        let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
        parent[ra] = rb;
    };
    for n in 0..3 {
        for s in 0..2 {
            let (corners, edges) = face(n, s);
            let signs = corners.map(is_in);
            let mut crossing = [0; 4];
            let mut count = 0;
            for i in (0..4).filter(|&i| signs[i] != signs[(i + 1) % 4]) {
                crossing[count] = i;
                count += 1;
            }
            match count {
                2 => union(edges[crossing[0]], edges[crossing[1]]),
                4 => {
                    if centre_inside(n, s) == signs[0] {
                        // Corners 0 and 2 meet through the centre; 1 and 3 are cut off.
                        union(edges[0], edges[1]);
                        union(edges[2], edges[3]);
                    } else {
                        union(edges[3], edges[0]);
                        union(edges[1], edges[2]);
                    }
                }
                _ => {}
            }
        }
    }
    let mut ids = [NONE; 12];
    let mut root_id = [NONE; 12];
    let mut count = 0;
    for (e, id) in ids.iter_mut().enumerate() {
        let (a, b) = edge_corners(e);
        if is_in(a) == is_in(b) {
            continue;
        }
        let r = find(&mut parent, e);
        if root_id[r] == NONE {
            root_id[r] = count;
            count += 1;
        }
        *id = root_id[r];
    }
    (ids, count)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Components of `mask` with every ambiguous face's centre `centre`.
    fn check(mask: u8, centre: bool, want: u32) {
        let (ids, count) = components(mask, |_, _| centre);
        assert_eq!(
            count, want,
            "mask {mask:08b}, centre inside {centre}: {ids:?}"
        );
        let crossings = (0..12)
            .filter(|&e| {
                let (a, b) = edge_corners(e);
                (mask >> a & 1) != (mask >> b & 1)
            })
            .count();
        assert_eq!(ids.iter().filter(|&&i| i != NONE).count(), crossings);
    }

    #[test]
    fn crossings_group_into_one_component_per_sheet() {
        check(0b0000_0001, false, 1); // one corner inside
        check(0b0000_0011, false, 1); // an edge inside
        check(0b0000_1111, false, 1); // a face: a flat sheet
        check(0b1000_0001, false, 2); // opposite corners: two sheets
        check(0b1000_0001, true, 2); // ... whatever the faces say: they share no face
        check(0b0000_1001, false, 2); // diagonal of a face, centre outside: two
        check(0b0000_1001, true, 1); // ... centre inside: one tunnel
        check(0b0110_1001, false, 4); // every other corner, all centres outside: four
        check(0b1111_1110, false, 1); // one corner outside
    }

    #[test]
    fn every_edge_has_two_corners_one_step_apart() {
        for e in 0..12 {
            let (a, b) = edge_corners(e);
            assert_eq!((a ^ b).count_ones(), 1, "edge {e}");
            assert_eq!(a ^ b, 1 << (e / 4), "edge {e} runs along its axis");
        }
        for n in 0..3 {
            for s in 0..2 {
                let (corners, edges) = face(n, s);
                for i in 0..4 {
                    let (a, b) = edge_corners(edges[i]);
                    let mut want = [corners[i], corners[(i + 1) % 4]];
                    want.sort();
                    assert_eq!([a.min(b), a.max(b)], want, "face ({n}, {s}) edge {i}");
                }
            }
        }
    }
}
