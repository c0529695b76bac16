//! The neighbours of a point among packed candidates, picked without a branch per
//! candidate: a distance test over coordinate columns that the compiler vectorises, then
//! each block of [`LANES`] flags turned into the list of its set lanes by one look-up.
//! The fused fluid pass selects its 3D neighbours this way; [`NearCandidates`] does it for
//! queries from one point set into another (wall particles and fluid).

use std::ops::Range;

use crate::Vector;
use crate::grid::CellGrid;

/// Candidates are tested this many at a time.
pub(crate) const LANES: usize = 8;

/// A padding lane's coordinate: far outside any support, with a finite square.
pub(crate) const PAD_X: f64 = 1e12;

/// For each mask of [`LANES`] bits, the lanes whose bit is set, in order, then zeros: a
/// block's neighbours are moved to the front of a buffer with one look-up.
const LEFT_PACK: [[u8; LANES]; 1 << LANES] = {
    let mut table = [[0; LANES]; 1 << LANES];
    let mut mask = 0;
    while mask < 1 << LANES {
        let (mut l, mut k) = (0, 0);
        while l < LANES {
            if mask & (1 << l) != 0 {
                table[mask][k] = l as u8;
                k += 1;
            }
            l += 1;
        }
        mask += 1;
    }
    table
};

/// The mask of [`LANES`] flags (0 or 1, one byte per lane): bit `l` is lane `l`'s flag.
/// One multiplication gathers the bytes' low bits into the top byte.
#[inline(always)]
fn lane_mask(flags: &[u8; LANES]) -> usize {
    let flags = u64::from_le_bytes(*flags);
    (flags.wrapping_mul(0x0102_0408_1020_4080) >> 56) as usize
}

/// The coordinates of the points `index` of `x` as one column per axis, padded with
/// [`PAD_X`] to whole blocks: the candidates [`select_within`] tests.
pub(crate) fn coordinate_columns<const D: usize>(
    index: &[u32],
    x: &[Vector<D>],
    cols: &mut [Vec<f64>; D],
) {
    let padded = index.len().div_ceil(LANES) * LANES;
    for (d, col) in cols.iter_mut().enumerate() {
        col.clear();
        col.extend(index.iter().map(|&b| x[b as usize][d]));
        col.resize(padded, PAD_X);
    }
}

/// The lanes of the columns `xs` (one per axis, padded with [`PAD_X`] to whole blocks)
/// with `min_r2 < r^2 < s2` from `p`, in order: their count, the lanes at the front of
/// `at`. `flags` is scratch.
#[inline(always)]
pub(crate) fn select_within<const D: usize>(
    xs: &[Vec<f64>; D],
    p: &Vector<D>,
    s2: f64,
    min_r2: f64,
    flags: &mut Vec<u8>,
    at: &mut Vec<u32>,
) -> usize {
    let len = xs[0].len();
    at.resize(len + LANES, 0);
    flags.resize(len, 0);
    let xs: [&[f64]; D] = std::array::from_fn(|d| &xs[d][..len]);
    for (i, flag) in flags.iter_mut().enumerate() {
        let r2 = Vector::<D>::from_fn(|d, _| p[d] - xs[d][i]).norm_squared();
        *flag = u8::from(r2 < s2 && r2 > min_r2);
    }
    let mut n = 0;
    for (j, block) in flags.chunks_exact(LANES).enumerate() {
        let mask = lane_mask(block.try_into().expect("LANES flags"));
        // Branch-free: the block's selected lanes are written to the front of `LANES`
        // entries at `n`, and `n` advances by their number.
        let base = (j * LANES) as u32;
        for (a, &l) in at[n..n + LANES].iter_mut().zip(&LEFT_PACK[mask]) {
            *a = base + u32::from(l);
        }
        n += mask.count_ones() as usize;
    }
    n
}

/// The points of another set near the queries of one cell: packed once per query cell,
/// then each query's neighbours selected among them.
pub struct NearCandidates<const D: usize> {
    /// The candidates' indices in the other set, increasing.
    index: Vec<u32>,
    /// Their coordinates, lane by lane, padded to whole blocks.
    x: [Vec<f64>; D],
    /// Scratch of the selection.
    flags: Vec<u8>,
    at: Vec<u32>,
    /// The last query's neighbours, as indices in the other set.
    near: Vec<u32>,
}

impl<const D: usize> Default for NearCandidates<D> {
    fn default() -> Self {
        Self {
            index: Vec::new(),
            x: std::array::from_fn(|_| Vec::new()),
            flags: Vec::new(),
            at: Vec::new(),
            near: Vec::new(),
        }
    }
}

impl<const D: usize> NearCandidates<D> {
    /// Take as candidates the points of `x` (sorted by `grid`) in the cells that meet the
    /// box `lo..=hi`.
    fn pack(&mut self, grid: &CellGrid<D>, x: &[Vector<D>], lo: &Vector<D>, hi: &Vector<D>) {
        self.index.clear();
        grid.for_each_range_in_box(lo, hi, |range| {
            self.index.extend(range.start as u32..range.end as u32);
        });
        coordinate_columns(&self.index, x, &mut self.x);
    }

    /// The candidates with `r^2 < s2` from `p`, as indices in the other set, increasing.
    fn within(&mut self, p: &Vector<D>, s2: f64) -> &[u32] {
        let n = select_within(&self.x, p, s2, -1.0, &mut self.flags, &mut self.at);
        self.near.clear();
        let index = &self.index;
        self.near
            .extend(self.at[..n].iter().map(|&at| index[at as usize]));
        &self.near
    }

    /// Calls `f(a, near)` for each query `a` in `queries` (increasing, indices of `qx`,
    /// which `qgrid` sorts), with `near` the points of `ox` (which `ogrid` sorts) within
    /// `support` of `qx[a]` (`r^2 < support^2`), increasing: the points a per-query visit
    /// of `ogrid.for_each_range` finds there, in its order. The candidates are packed once
    /// per query cell, from the box of its points widened by `support`.
    pub fn for_each_query(
        &mut self,
        (qgrid, qx): (&CellGrid<D>, &[Vector<D>]),
        queries: Range<usize>,
        (ogrid, ox): (&CellGrid<D>, &[Vector<D>]),
        support: f64,
        mut f: impl FnMut(usize, &[u32]),
    ) {
        if queries.is_empty() {
            return;
        }
        let s2 = support * support;
        let reach = Vector::<D>::repeat(support);
        let mut cell = qgrid.cell_of_point(queries.start);
        let mut packed = None;
        for a in queries {
            while qgrid.points_in(cell).end <= a {
                cell += 1;
            }
            if packed != Some(cell) {
                let (lo, hi) = qgrid.points_box(cell, qx).expect("a query's cell holds it");
                self.pack(ogrid, ox, &(lo - reach), &(hi + reach));
                packed = Some(cell);
            }
            f(a, self.within(&qx[a], s2));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_mask_and_left_pack_list_the_flagged_lanes_in_order() {
        for (mask, packed) in LEFT_PACK.iter().enumerate() {
            let flags: [u8; LANES] = std::array::from_fn(|l| u8::from(mask & (1 << l) != 0));
            assert_eq!(lane_mask(&flags), mask);
            let set: Vec<u8> = (0..LANES as u8)
                .filter(|&l| flags[l as usize] == 1)
                .collect();
            assert_eq!(&packed[..set.len()], &set[..], "mask {mask:#010b}");
            assert!(packed[set.len()..].iter().all(|&l| l == 0));
        }
    }

    /// A pseudo-random generator in [0, 1).
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Queries from one cloud into another, overlapping it in part, with points on the
    /// same lattice (distance zero) and at exactly the support: each query's neighbours are
    /// those of a visit of `for_each_range` with a branch per point, in the same order.
    fn finds_what_a_per_query_visit_finds<const D: usize>() {
        let mut rnd = uniform(7 + D as u64);
        let support = 0.1;
        let cloud = |rnd: &mut dyn FnMut() -> f64, n: usize, shift: f64| -> Vec<Vector<D>> {
            (0..n)
                .map(|i| {
                    if i % 9 == 0 {
                        // On a lattice of spacing support / 2, shared by both clouds.
                        Vector::<D>::from_fn(|d, _| {
                            0.05 * ((rnd() * 6.0).floor() + if d == 0 { 4.0 } else { 0.0 })
                        })
                    } else {
                        Vector::<D>::from_fn(|d, _| rnd() * 0.6 + if d == 0 { shift } else { 0.0 })
                    }
                })
                .collect()
        };
        let sorted = |x: Vec<Vector<D>>| {
            let (grid, order) = CellGrid::build(&x, support);
            let x: Vec<_> = order.iter().map(|&o| x[o as usize]).collect();
            (grid, x)
        };
        let (qgrid, qx) = sorted(cloud(&mut rnd, 700, 0.0));
        let (ogrid, ox) = sorted(cloud(&mut rnd, 900, 0.3));
        let mut cand = NearCandidates::<D>::default();
        let (mut visited, mut pairs, mut zero) = (0, 0, 0);
        // Two query ranges that start inside a cell.
        for queries in [0..350, 350..qx.len()] {
            cand.for_each_query((&qgrid, &qx), queries, (&ogrid, &ox), support, |a, near| {
                let mut expected = vec![];
                ogrid.for_each_range(&qx[a], |r| {
                    for w in r {
                        if (qx[a] - ox[w]).norm_squared() < support * support {
                            expected.push(w as u32);
                        }
                    }
                });
                assert_eq!(near, &expected[..], "query {a}");
                visited += 1;
                pairs += near.len();
                zero += near.iter().filter(|&&w| ox[w as usize] == qx[a]).count();
            });
        }
        assert_eq!(visited, qx.len());
        assert!(pairs > qx.len(), "{pairs}");
        assert!(zero > 0, "no pair at distance zero");
    }

    #[test]
    fn finds_what_a_per_query_visit_finds_2d() {
        finds_what_a_per_query_visit_finds::<2>();
    }

    #[test]
    fn finds_what_a_per_query_visit_finds_3d() {
        finds_what_a_per_query_visit_finds::<3>();
    }
}
