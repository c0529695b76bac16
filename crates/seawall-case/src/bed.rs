//! The bed under a still-water fill: a 2D profile `z = b(x)` (polyline) or a 3D bathymetry
//! surface `z = b(x, y)` (triangle mesh), read as the highest point of the bed on the
//! vertical line through a point. Geometry only: the fill uses it to keep the lattice points
//! that lie above the bed (and far enough from it) and below the water level.

use crate::geometry::TriMesh;

/// A bed, in the case's dimension.
#[derive(Clone, Debug, PartialEq)]
pub enum Bed {
    /// 2D: the segments of a polyline in the x-z plane.
    Profile(Vec<[f64; 2]>),
    /// 3D: a triangle mesh, with its triangles bucketed by their x-y bounding boxes.
    Surface(SurfaceIndex),
}

/// The triangles of a 3D bed, as corner coordinates, and a uniform x-y grid of buckets
/// listing the triangles whose bounding box meets each bucket.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceIndex {
    triangles: Vec<[[f64; 3]; 3]>,
    origin: [f64; 2],
    cell: f64,
    shape: [usize; 2],
    buckets: Vec<Vec<u32>>,
}

impl SurfaceIndex {
    /// The index of `mesh`, with about one triangle per bucket.
    pub fn new(mesh: &TriMesh) -> Self {
        let triangles: Vec<[[f64; 3]; 3]> = mesh
            .triangles
            .iter()
            .map(|t| t.map(|i| mesh.vertices[i as usize]))
            .collect();
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for v in triangles.iter().flatten() {
            for a in 0..2 {
                lo[a] = lo[a].min(v[a]);
                hi[a] = hi[a].max(v[a]);
            }
        }
        let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
        let n = (triangles.len() as f64).sqrt().ceil().clamp(1.0, 1024.0);
        let cell = span / n;
        let shape = [0, 1].map(|a| (((hi[a] - lo[a]) / cell).floor() as usize + 1).min(1024));
        let mut buckets = vec![Vec::new(); shape[0] * shape[1]];
        let index =
            |x: f64, a: usize| (((x - lo[a]) / cell).floor().max(0.0) as usize).min(shape[a] - 1);
        for (k, t) in triangles.iter().enumerate() {
            let (mut tl, mut th) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for v in t {
                for a in 0..2 {
                    tl[a] = tl[a].min(v[a]);
                    th[a] = th[a].max(v[a]);
                }
            }
            for i in index(tl[0], 0)..=index(th[0], 0) {
                for j in index(tl[1], 1)..=index(th[1], 1) {
                    buckets[i * shape[1] + j].push(k as u32);
                }
            }
        }
        Self {
            triangles,
            origin: lo,
            cell,
            shape,
            buckets,
        }
    }

    /// How many triangles the vertical ray up from `p` crosses: odd inside a closed surface,
    /// even outside. The ray is moved sideways by a hair (1e-7 of a bucket, along an
    /// irrational direction) so that it never passes exactly through an edge or a vertex,
    /// where two triangles would both, or neither, count it.
    pub fn crossings_above(&self, p: &[f64]) -> usize {
        let x = p[0] + 1e-7 * self.cell * std::f64::consts::FRAC_1_SQRT_2;
        let y = p[1] + 1e-7 * self.cell * std::f64::consts::FRAC_1_PI;
        self.near(x, y)
            .iter()
            .filter(|&&k| {
                let t = &self.triangles[k as usize];
                barycentric(t, x, y)
                    .is_some_and(|(u, v)| u > 0.0 && v > 0.0 && u + v < 1.0 && z_at(t, u, v) > p[2])
            })
            .count()
    }

    /// Lower and upper corners of the bounding box of the triangles.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in self.triangles.iter().flatten() {
            for a in 0..3 {
                lo[a] = lo[a].min(v[a]);
                hi[a] = hi[a].max(v[a]);
            }
        }
        (lo, hi)
    }

    /// The triangles whose bounding box may contain `(x, y)`.
    fn near(&self, x: f64, y: f64) -> &[u32] {
        let i = ((x - self.origin[0]) / self.cell).floor();
        let j = ((y - self.origin[1]) / self.cell).floor();
        if i < 0.0 || j < 0.0 || i >= self.shape[0] as f64 || j >= self.shape[1] as f64 {
            return &[];
        }
        &self.buckets[i as usize * self.shape[1] + j as usize]
    }
}

impl Bed {
    /// The horizontal bounding box of the bed: its `x` range in 2D, `x` and `y` in 3D.
    pub fn extent(&self) -> (Vec<f64>, Vec<f64>) {
        match self {
            Bed::Profile(points) => {
                let xs = points.iter().map(|p| p[0]);
                let lo = xs.clone().fold(f64::INFINITY, f64::min);
                (vec![lo], vec![xs.fold(f64::NEG_INFINITY, f64::max)])
            }
            Bed::Surface(index) => {
                let (lo, hi) = index.bounds();
                (lo[..2].to_vec(), hi[..2].to_vec())
            }
        }
    }

    /// The highest elevation of the bed on the vertical line through `p` (its horizontal
    /// coordinates; the last one is ignored), and the vertical component of the bed's unit
    /// normal there (1 on a flat bed); `None` where the bed does not reach below `p`'s
    /// horizontal position, or is vertical there.
    pub fn height(&self, p: &[f64]) -> Option<(f64, f64)> {
        let mut best: Option<(f64, f64)> = None;
        let mut offer = |z: f64, nz: f64| {
            if nz > 1e-12 && best.is_none_or(|(b, _)| z > b) {
                best = Some((z, nz));
            }
        };
        match self {
            Bed::Profile(points) => {
                let x = p[0];
                for s in points.windows(2) {
                    let (a, b) = (s[0], s[1]);
                    let (l, r) = if a[0] <= b[0] { (a, b) } else { (b, a) };
                    if x < l[0] || x > r[0] || r[0] == l[0] {
                        continue;
                    }
                    let t = (x - l[0]) / (r[0] - l[0]);
                    let (dx, dz) = (r[0] - l[0], r[1] - l[1]);
                    offer(l[1] + t * dz, dx / dx.hypot(dz));
                }
            }
            Bed::Surface(index) => {
                let (x, y) = (p[0], p[1]);
                for &k in index.near(x, y) {
                    let t = &index.triangles[k as usize];
                    let Some((u, v)) = barycentric(t, x, y) else {
                        continue;
                    };
                    if u < 0.0 || v < 0.0 || u + v > 1.0 {
                        continue;
                    }
                    let z = z_at(t, u, v);
                    let [a, b, c] = *t;
                    let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                    let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                    let n = [
                        e1[1] * e2[2] - e1[2] * e2[1],
                        e1[2] * e2[0] - e1[0] * e2[2],
                        e1[0] * e2[1] - e1[1] * e2[0],
                    ];
                    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                    offer(z, n[2].abs() / len);
                }
            }
        }
        best
    }

    /// Whether `p` lies above the bed by at least `clearance`, measured along the bed's
    /// normal (the vertical height above the bed times the normal's vertical component).
    pub fn clears(&self, p: &[f64], clearance: f64) -> bool {
        let z = p[p.len() - 1];
        self.height(p)
            .is_some_and(|(b, nz)| (z - b) * nz >= clearance * (1.0 - 1e-9))
    }
}

/// The barycentric coordinates `(u, v)` of `(x, y)` in the x-y projection of triangle `t`
/// (the point is `a + u (b - a) + v (c - a)`); `None` if the projection is degenerate.
fn barycentric(t: &[[f64; 3]; 3], x: f64, y: f64) -> Option<(f64, f64)> {
    let [a, b, c] = t;
    let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if det == 0.0 {
        return None;
    }
    let u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
    let v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
    Some((u, v))
}

/// The elevation of triangle `t` at barycentric coordinates `(u, v)`.
fn z_at(t: &[[f64; 3]; 3], u: f64, v: f64) -> f64 {
    let [a, b, c] = t;
    a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_profile_gives_the_height_and_slope_under_a_point() {
        // Flat to x = 2, then a 1:2 slope.
        let bed = Bed::Profile(vec![[0.0, 0.0], [2.0, 0.0], [4.0, 1.0]]);
        let (z, nz) = bed.height(&[1.0, 5.0]).unwrap();
        assert_eq!((z, nz), (0.0, 1.0));
        let (z, nz) = bed.height(&[3.0, 5.0]).unwrap();
        assert!((z - 0.5).abs() < 1e-15);
        assert!((nz - 2.0 / 5f64.sqrt()).abs() < 1e-15);
        assert!(bed.height(&[5.0, 0.0]).is_none());
        // 0.2 above the slope vertically is 0.2 * 2/sqrt(5) = 0.179 along its normal.
        assert!(bed.clears(&[3.0, 0.7], 0.17));
        assert!(!bed.clears(&[3.0, 0.7], 0.18));
        assert!(!bed.clears(&[3.0, 0.4], 0.0));
    }

    #[test]
    fn a_mesh_bed_gives_the_highest_surface_below_a_point() {
        // Two triangles of the plane z = 0.1 x over [0, 1]^2.
        let mesh = TriMesh {
            vertices: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.1],
                [1.0, 1.0, 0.1],
                [0.0, 1.0, 0.0],
            ],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        };
        let bed = Bed::Surface(SurfaceIndex::new(&mesh));
        for (x, y) in [(0.25, 0.1), (0.5, 0.9), (0.99, 0.5)] {
            let (z, nz) = bed.height(&[x, y, 3.0]).unwrap();
            assert!((z - 0.1 * x).abs() < 1e-15, "{x} {y}: {z}");
            assert!((nz - 1.0 / 1.01f64.sqrt()).abs() < 1e-12);
        }
        assert!(bed.height(&[1.5, 0.5, 0.0]).is_none());
    }

    #[test]
    fn a_ray_up_crosses_a_closed_surface_an_odd_number_of_times_from_inside() {
        // The unit cube as 12 triangles: two per face.
        let v: Vec<[f64; 3]> = (0..8)
            .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
            .collect();
        let faces = [
            [0, 1, 3, 2],
            [4, 6, 7, 5],
            [0, 4, 5, 1],
            [2, 3, 7, 6],
            [0, 2, 6, 4],
            [1, 5, 7, 3],
        ];
        let triangles = faces
            .iter()
            .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
            .collect();
        let cube = SurfaceIndex::new(&TriMesh {
            vertices: v,
            triangles,
        });
        // Inside, including on the diagonal that two top triangles share.
        for p in [
            [0.3, 0.6, 0.5],
            [0.5, 0.5, 0.1],
            [0.25, 0.25, 0.9],
            [0.5, 0.0, 0.5],
        ] {
            assert_eq!(cube.crossings_above(&p), 1, "{p:?}");
        }
        for p in [[0.5, 0.5, 1.5], [0.5, 0.5, -0.5], [1.5, 0.5, 0.5]] {
            assert_eq!(cube.crossings_above(&p) % 2, 0, "{p:?}");
        }
        assert_eq!(cube.bounds(), ([0.0; 3], [1.0; 3]));
    }
}
