//! Uniform cell grid for the neighbour search.
//!
//! The cell size is the kernel support, so all neighbours of a particle lie in its own and
//! the `3^D - 1` adjacent cells. Particles are sorted by cell with a counting sort; with
//! the x index running fastest, the three cells of a row are one contiguous index range,
//! so a neighbour query visits `3^(D-1)` contiguous ranges.

use rayon::prelude::*;

use crate::{Vector, chunk_len};

/// The fewest points per rayon task of the grid build ([`chunk_len`]).
const MIN_CHUNK: usize = 1024;

/// A cell grid over a set of points sorted by cell.
#[derive(Clone, Debug)]
pub struct CellGrid<const D: usize> {
    origin: Vector<D>,
    inv_cell: f64,
    dims: [usize; D],
    /// `cell_start[c]..cell_start[c + 1]` are the (sorted) points in cell `c`.
    cell_start: Vec<u32>,
}

/// The smallest and largest coordinates of a set of points, per axis.
struct Bounds<const D: usize>([f64; D], [f64; D]);

impl<const D: usize> Bounds<D> {
    fn empty() -> Self {
        Self([f64::INFINITY; D], [f64::NEG_INFINITY; D])
    }

    fn union(self, other: Self) -> Self {
        Self(
            std::array::from_fn(|d| self.0[d].min(other.0[d])),
            std::array::from_fn(|d| self.1[d].max(other.1[d])),
        )
    }

    /// The bounds as points, both the origin for no points.
    fn or_zero(self) -> (Vector<D>, Vector<D>) {
        if self.0[0] > self.1[0] {
            (Vector::zeros(), Vector::zeros())
        } else {
            (Vector::from(self.0), Vector::from(self.1))
        }
    }
}

/// The bounds of `x`, from [`LANES`] running minima and maxima per axis (one chain of
/// dependent comparisons would take a few cycles per point; these vectorise).
fn bounds<const D: usize>(x: &[Vector<D>]) -> Bounds<D> {
    const LANES: usize = 8;
    let mut lo = [[f64::INFINITY; LANES]; D];
    let mut hi = [[f64::NEG_INFINITY; LANES]; D];
    let mut blocks = x.chunks_exact(LANES);
    for block in &mut blocks {
        for d in 0..D {
            for (l, p) in block.iter().enumerate() {
                lo[d][l] = lo[d][l].min(p[d]);
                hi[d][l] = hi[d][l].max(p[d]);
            }
        }
    }
    for (l, p) in blocks.remainder().iter().enumerate() {
        for d in 0..D {
            lo[d][l] = lo[d][l].min(p[d]);
            hi[d][l] = hi[d][l].max(p[d]);
        }
    }
    Bounds(
        std::array::from_fn(|d| lo[d].iter().fold(f64::INFINITY, |m, &c| m.min(c))),
        std::array::from_fn(|d| hi[d].iter().fold(f64::NEG_INFINITY, |m, &c| m.max(c))),
    )
}

impl<const D: usize> CellGrid<D> {
    /// Sort `x` into cells of size `cell`. Returns the grid and the order (new index `k`
    /// holds old index `order[k]`) in which the points must be stored for it to apply.
    /// The sort is stable, so the result does not depend on threads.
    pub fn build(x: &[Vector<D>], cell: f64) -> (Self, Vec<u32>) {
        let (mut cells, mut order) = (vec![0; x.len()], vec![0; x.len()]);
        let grid = Self::build_into(x, cell, &mut cells, &mut order);
        (grid, order)
    }

    /// [`Self::build`] into storage of the caller's, one entry per point: `cells` (each
    /// point's cell, free again on return) and `order`.
    pub fn build_into(x: &[Vector<D>], cell: f64, cells: &mut [u32], order: &mut [u32]) -> Self {
        assert!(
            cells.len() == x.len() && order.len() == x.len(),
            "one entry per point"
        );
        // The bounding box and each point's cell in parallel (a minimum and a maximum do not
        // depend on the order); the counting sort itself is serial.
        let chunk = chunk_len(x.len(), MIN_CHUNK);
        let (lo, hi) = x
            .par_chunks(chunk)
            .map(bounds)
            .reduce(Bounds::empty, Bounds::union)
            .or_zero();
        // One empty cell of padding on each side keeps the 3^D stencil inside the grid.
        let origin = lo - Vector::repeat(cell);
        let mut dims = [0usize; D];
        for d in 0..D {
            dims[d] = (((hi[d] - origin[d]) / cell).floor() as usize) + 2;
        }
        let grid = Self {
            origin,
            inv_cell: 1.0 / cell,
            dims,
            cell_start: Vec::new(),
        };
        let ncells: usize = dims.iter().product();
        cells
            .par_iter_mut()
            .zip(x.par_iter())
            .with_min_len(chunk)
            .for_each(|(c, p)| *c = grid.cell_of(p) as u32);
        let mut count = vec![0u32; ncells + 1];
        for &c in cells.iter() {
            count[c as usize + 1] += 1;
        }
        for c in 0..ncells {
            count[c + 1] += count[c];
        }
        let mut next = count.clone();
        for (i, &c) in cells.iter().enumerate() {
            let slot = &mut next[c as usize];
            order[*slot as usize] = i as u32;
            *slot += 1;
        }
        Self {
            cell_start: count,
            ..grid
        }
    }

    /// Integer cell coordinates of `p` (clamped into the grid).
    #[inline(always)]
    fn coords(&self, p: &Vector<D>) -> [usize; D] {
        let mut c = [0usize; D];
        for d in 0..D {
            let k = ((p[d] - self.origin[d]) * self.inv_cell).floor();
            c[d] = (k.max(0.0) as usize).min(self.dims[d] - 1);
        }
        c
    }

    #[inline(always)]
    fn linear(&self, c: &[usize; D]) -> usize {
        let mut idx = 0;
        for d in (0..D).rev() {
            idx = idx * self.dims[d] + c[d];
        }
        idx
    }

    #[inline(always)]
    fn cell_of(&self, p: &Vector<D>) -> usize {
        self.linear(&self.coords(p))
    }

    /// The grid of the points `i` with `keep[i]` (indices in the grid's order), the others
    /// taken out: the same cells, so the kept points, in their order, are still sorted.
    pub fn retain(&mut self, keep: &[bool]) {
        let (mut removed, mut i) = (0, 0);
        for start in &mut self.cell_start {
            let end = *start as usize;
            removed += keep[i..end].iter().filter(|&&k| !k).count() as u32;
            i = end;
            *start -= removed;
        }
    }

    /// Number of points the grid was built over.
    pub fn len(&self) -> usize {
        self.cell_start.last().map_or(0, |&n| n as usize)
    }

    /// Whether the grid holds no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The cell that holds sorted point `i` (`i < len()`).
    pub fn cell_of_point(&self, i: usize) -> usize {
        self.cell_start.partition_point(|&s| s as usize <= i) - 1
    }

    /// The sorted points in `cell`: `cell_start[cell]..cell_start[cell + 1]`.
    #[inline(always)]
    pub fn points_in(&self, cell: usize) -> std::ops::Range<usize> {
        self.cell_start[cell] as usize..self.cell_start[cell + 1] as usize
    }

    /// Calls `f(range)` for each contiguous range of sorted point indices that may hold
    /// neighbours of `p` (within one cell size).
    #[inline(always)]
    pub fn for_each_range(&self, p: &Vector<D>, f: impl FnMut(std::ops::Range<usize>)) {
        if self.in_reach(p) {
            self.ranges_around(self.coords(p), f);
        }
    }

    /// Whether `p` may have neighbours among the points: a point outside the grid (a query
    /// for another point set) has none unless it is within one cell of it.
    #[inline(always)]
    fn in_reach(&self, p: &Vector<D>) -> bool {
        (0..D).all(|d| {
            let k = (p[d] - self.origin[d]) * self.inv_cell;
            (-1.0..=self.dims[d] as f64 + 1.0).contains(&k)
        })
    }

    /// The cell whose neighbourhood [`Self::for_each_range`] visits for `p`, or `None` where
    /// it visits none; with [`Self::occupied_neighbourhoods`], a query can skip the empty
    /// ones without visiting them.
    #[inline(always)]
    pub fn neighbourhood_of(&self, p: &Vector<D>) -> Option<usize> {
        self.in_reach(p).then(|| self.cell_of(p))
    }

    /// For each cell, whether it or a cell adjacent to it holds a point.
    pub fn occupied_neighbourhoods(&self) -> Vec<bool> {
        let cells = self.cell_start.len().saturating_sub(1);
        (0..cells)
            .map(|c| {
                let mut any = false;
                self.for_each_range_of_cell(c, |range| any |= !range.is_empty());
                any
            })
            .collect()
    }

    /// Calls `f(range)` for each contiguous range of sorted point indices in `cell` and
    /// the cells adjacent to it: every point within one cell size of a point in `cell`.
    #[inline(always)]
    pub fn for_each_range_of_cell(&self, cell: usize, f: impl FnMut(std::ops::Range<usize>)) {
        let mut c = [0usize; D];
        let mut rem = cell;
        for (cd, &n) in c.iter_mut().zip(&self.dims) {
            *cd = rem % n;
            rem /= n;
        }
        self.ranges_around(c, f);
    }

    /// The `3^(D-1)` rows of three cells around cell coordinates `c`, as index ranges.
    #[inline(always)]
    fn ranges_around(&self, c: [usize; D], mut f: impl FnMut(std::ops::Range<usize>)) {
        let x0 = c[0].saturating_sub(1);
        let x1 = (c[0] + 1).min(self.dims[0] - 1);
        let rows = 3usize.pow(D as u32 - 1);
        for r in 0..rows {
            let mut cc = c;
            cc[0] = x0;
            let mut rem = r;
            let mut inside = true;
            for d in 1..D {
                let off = (rem % 3) as isize - 1;
                rem /= 3;
                let k = c[d] as isize + off;
                if k < 0 || k >= self.dims[d] as isize {
                    inside = false;
                    break;
                }
                cc[d] = k as usize;
            }
            if !inside {
                continue;
            }
            let first = self.linear(&cc);
            let last = first + (x1 - x0);
            let start = self.cell_start[first] as usize;
            let end = self.cell_start[last + 1] as usize;
            if start < end {
                f(start..end);
            }
        }
    }

    /// Calls `f(range)` for each contiguous range of sorted point indices in the cells that
    /// meet the box `lo..=hi`, in increasing order: every point inside the box, and others.
    pub fn for_each_range_in_box(
        &self,
        lo: &Vector<D>,
        hi: &Vector<D>,
        mut f: impl FnMut(std::ops::Range<usize>),
    ) {
        let (mut a, mut b) = ([0usize; D], [0usize; D]);
        for d in 0..D {
            let kl = ((lo[d] - self.origin[d]) * self.inv_cell).floor();
            let kh = ((hi[d] - self.origin[d]) * self.inv_cell).floor();
            let last = (self.dims[d] - 1) as f64;
            // Also false for an empty box or a NaN corner: such a box meets no cell.
            if !(kh >= 0.0 && kl <= last && kl <= kh) {
                return;
            }
            a[d] = kl.max(0.0) as usize;
            b[d] = kh.min(last) as usize;
        }
        // The rows of cells along x, with the other coordinates counted up from `a`, y first.
        let mut c = a;
        loop {
            let first = self.linear(&c);
            let start = self.cell_start[first] as usize;
            let end = self.cell_start[first + b[0] - a[0] + 1] as usize;
            if start < end {
                f(start..end);
            }
            let mut d = 1;
            loop {
                if d == D {
                    return;
                }
                if c[d] < b[d] {
                    c[d] += 1;
                    break;
                }
                c[d] = a[d];
                d += 1;
            }
        }
    }

    /// The smallest box holding the sorted points in `cell`, or `None` for an empty cell.
    pub fn points_box(&self, cell: usize, x: &[Vector<D>]) -> Option<(Vector<D>, Vector<D>)> {
        let pts = &x[self.points_in(cell)];
        let first = pts.first()?;
        Some(
            pts.iter()
                .fold((*first, *first), |(lo, hi), p| (lo.inf(p), hi.sup(p))),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    /// A pseudo-random cloud of 500 points in 3 x 2.
    fn cloud() -> Vec<Vector2<f64>> {
        let mut s = 12345u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..500)
            .map(|_| Vector2::new(rnd() * 3.0, rnd() * 2.0 - 5.0))
            .collect()
    }

    /// Taking points out of a grid leaves each kept point in its cell: the cells' ranges are
    /// those of a count over the kept points alone, in the same cells.
    #[test]
    fn retain_keeps_every_kept_point_in_its_cell() {
        let x = cloud();
        let (mut grid, _) = CellGrid::build(&x, 0.21);
        let cells: Vec<usize> = (0..x.len()).map(|i| grid.cell_of_point(i)).collect();
        let keep: Vec<bool> = (0..x.len()).map(|i| i % 7 != 3 && i != 0).collect();
        grid.retain(&keep);
        let kept: Vec<usize> = cells
            .iter()
            .zip(&keep)
            .filter_map(|(&c, &k)| k.then_some(c))
            .collect();
        assert_eq!(grid.len(), kept.len());
        for (i, &c) in kept.iter().enumerate() {
            assert_eq!(grid.cell_of_point(i), c);
        }
    }

    /// A box query visits every point in the box; an empty box, a NaN corner and a box off
    /// the grid visit none.
    #[test]
    fn a_box_query_covers_the_box_and_nothing_for_an_empty_or_nan_box() {
        let x = cloud();
        let (grid, order) = CellGrid::build(&x, 0.21);
        let sorted: Vec<_> = order.iter().map(|&o| x[o as usize]).collect();
        let visit = |lo: Vector2<f64>, hi: Vector2<f64>| {
            let mut found = vec![];
            grid.for_each_range_in_box(&lo, &hi, |r| found.extend(r));
            found
        };
        let (lo, hi) = (Vector2::new(0.5, -4.5), Vector2::new(1.3, -3.9));
        let found = visit(lo, hi);
        let inside: Vec<usize> = (0..sorted.len())
            .filter(|&j| (0..2).all(|d| sorted[j][d] >= lo[d] && sorted[j][d] <= hi[d]))
            .collect();
        assert!(!inside.is_empty());
        assert!(inside.iter().all(|j| found.contains(j)));
        assert!(
            found.windows(2).all(|w| w[0] < w[1]),
            "increasing, each once"
        );
        assert!(visit(hi, lo).is_empty());
        assert!(visit(Vector2::new(f64::NAN, -4.5), hi).is_empty());
        assert!(visit(Vector2::new(10.0, -4.5), Vector2::new(11.0, -3.9)).is_empty());
    }

    #[test]
    fn finds_exactly_the_neighbours_within_the_cell_size() {
        // A pseudo-random cloud; compare against brute force.
        let x = cloud();
        let cell = 0.21;
        let (grid, order) = CellGrid::build(&x, cell);
        let sorted: Vec<_> = order.iter().map(|&o| x[o as usize]).collect();
        for p in &sorted {
            let mut found = vec![];
            grid.for_each_range(p, |r| {
                for j in r {
                    if (sorted[j] - p).norm() < cell {
                        found.push(j);
                    }
                }
            });
            found.sort();
            let brute: Vec<usize> = (0..sorted.len())
                .filter(|&j| (sorted[j] - p).norm() < cell)
                .collect();
            assert_eq!(found, brute);
        }
        // The ranges of a point's cell are those of the point.
        assert_eq!(grid.len(), sorted.len());
        for (i, p) in sorted.iter().enumerate() {
            let cell = grid.cell_of_point(i);
            assert!(grid.points_in(cell).contains(&i));
            let (mut by_point, mut by_cell) = (vec![], vec![]);
            grid.for_each_range(p, |r| by_point.push(r));
            grid.for_each_range_of_cell(cell, |r| by_cell.push(r));
            assert_eq!(by_point, by_cell);
        }
    }

    #[test]
    fn queries_outside_the_points_box_find_exactly_the_neighbours() {
        // Gauges query points anywhere: around and far outside the cloud, where the grid
        // clamps them to its border cells. Compare against brute force, in 2D and 3D.
        let mut s = 99u64;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let cell = 0.1;
        let x: Vec<Vector<3>> = (0..400)
            .map(|_| Vector::<3>::new(rnd(), rnd() * 0.5, rnd() * 0.3 + 2.0))
            .collect();
        let (grid, order) = CellGrid::build(&x, cell);
        let sorted: Vec<_> = order.iter().map(|&o| x[o as usize]).collect();
        let (lo, hi) = (
            Vector::<3>::new(0.0, 0.0, 2.0),
            Vector::<3>::new(1.0, 0.5, 2.3),
        );
        let occupied = grid.occupied_neighbourhoods();
        let (mut checked, mut skipped) = (0, 0);
        for k in 0..3000 {
            // Points in the box widened by three cells, and a few far away.
            let far = if k % 10 == 0 { 100.0 } else { 1.0 };
            let q = Vector::<3>::from_fn(|d, _| {
                lo[d] - 3.0 * cell * far + rnd() * (hi[d] - lo[d] + 6.0 * cell * far)
            });
            let mut found = vec![];
            grid.for_each_range(&q, |r| {
                found.extend(r.filter(|&j| (sorted[j] - q).norm() < cell));
            });
            found.sort();
            let brute: Vec<usize> = (0..sorted.len())
                .filter(|&j| (sorted[j] - q).norm() < cell)
                .collect();
            assert_eq!(found, brute, "{q:?}");
            checked += usize::from(!brute.is_empty());
            // The neighbourhood look-up skips a query only where no range holds a point.
            let mut any = false;
            grid.for_each_range(&q, |r| any |= !r.is_empty());
            let occupied = grid.neighbourhood_of(&q).is_some_and(|c| occupied[c]);
            assert_eq!(occupied, any, "{q:?}");
            skipped += usize::from(!occupied);
        }
        assert!(checked > 300, "{checked}");
        assert!(skipped > 300, "{skipped}");
        // The 2D grid too, on its axis of clamping.
        let x2 = vec![Vector2::new(0.0, 0.0), Vector2::new(0.05, 0.0)];
        let (grid2, _) = CellGrid::build(&x2, cell);
        for (q, n) in [
            ((-0.09, 0.0), 1),
            ((-0.11, 0.0), 0),
            ((0.14, 0.0), 1),
            ((0.0, -0.2), 0),
        ] {
            let q = Vector2::new(q.0, q.1);
            let mut found = 0;
            grid2.for_each_range(&q, |r| {
                found += r.filter(|&j| (x2[j] - q).norm() < cell).count();
            });
            assert_eq!(found, n, "{q:?}");
        }
    }
}
