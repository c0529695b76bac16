//! Geometry import: 2D polylines from CSV (beaches, bathymetry) and 3D triangle meshes from
//! STL, with the checks a wall or a fluid bottom needs.
//!
//! Every error names the file and, where there is one, the line, and says what was expected:
//! `geometry/beach.csv:7: expected two numbers "x,z", found "1.0;2.0"`.
//!
//! The checks are also available on points already in memory ([`check_polyline`],
//! [`check_triangles`], [`check_closed`]), for walls given inline in a case file; those errors
//! name points and triangles by their 0-based index and carry no file until
//! [`GeometryError::in_file`] gives them one.

use std::collections::HashMap;
use std::fmt;
use std::io::Cursor;
use std::path::Path;

/// A problem with a geometry file, or with geometry given inline.
///
/// Displayed as `FILE:LINE: message`, `FILE: message` (no line), or `message` (no file).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeometryError {
    /// The file, as given to the reader; `None` for a check of geometry held in memory.
    pub file: Option<String>,
    /// 1-based line in the file, where the problem has one.
    pub line: Option<usize>,
    /// What was expected, and what was found.
    pub message: String,
}

impl GeometryError {
    fn new(file: &str, line: Option<usize>, message: impl Into<String>) -> Self {
        Self {
            file: Some(file.to_owned()),
            line,
            message: message.into(),
        }
    }

    fn bare(message: impl Into<String>) -> Self {
        Self {
            file: None,
            line: None,
            message: message.into(),
        }
    }

    /// The same error, attributed to `file` (for a check run on a mesh read from it, such as
    /// [`check_closed`] after [`read_stl`]).
    pub fn in_file(self, file: impl Into<String>) -> Self {
        Self {
            file: Some(file.into()),
            ..self
        }
    }
}

impl fmt::Display for GeometryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.file, self.line) {
            (Some(file), Some(line)) => write!(f, "{file}:{line}: ")?,
            (Some(file), None) => write!(f, "{file}: ")?,
            (None, _) => {}
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for GeometryError {}

/// A triangle mesh in SI units, with welded vertices: each distinct position appears once in
/// `vertices`, so triangles that share a corner share its index. The fields are those of
/// [`seawall_boundary::WallSpec::TriMesh`], and `From` converts one into the other.
#[derive(Clone, Debug, PartialEq)]
pub struct TriMesh {
    /// Vertex positions [m].
    pub vertices: Vec<[f64; 3]>,
    /// Vertex indices of each triangle, in the file's order and orientation.
    pub triangles: Vec<[u32; 3]>,
}

impl From<TriMesh> for seawall_boundary::WallSpec {
    fn from(m: TriMesh) -> Self {
        seawall_boundary::WallSpec::TriMesh {
            vertices: m.vertices,
            triangles: m.triangles,
        }
    }
}

/// Reads a 2D polyline (a beach or bathymetry profile) from a CSV file of `x,z` points in
/// metres, one point per line.
///
/// Allowed besides the points: one header line `x,z` or `x_m,z_m` before the first point,
/// lines whose first non-blank character is `#` (comments), and blank lines. Spaces around
/// the numbers are allowed. The points must pass [`check_polyline`]; its errors name the
/// lines of the offending points here.
pub fn read_polyline_csv(path: impl AsRef<Path>) -> Result<Vec<[f64; 2]>, GeometryError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| GeometryError::new(&file, None, format!("cannot read the file: {e}")))?;
    let mut points = Vec::new();
    let mut lines = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let s = raw.trim();
        if s.is_empty() || s.starts_with('#') {
            continue;
        }
        if points.is_empty() && is_header(s) {
            continue;
        }
        let found = || format!("expected two numbers \"x,z\", found \"{s}\"");
        let fields: Vec<&str> = s.split(',').map(str::trim).collect();
        let [xs, zs] = fields[..] else {
            return Err(GeometryError::new(&file, Some(line), found()));
        };
        let (Ok(x), Ok(z)) = (xs.parse::<f64>(), zs.parse::<f64>()) else {
            return Err(GeometryError::new(&file, Some(line), found()));
        };
        if !x.is_finite() || !z.is_finite() {
            return Err(GeometryError::new(
                &file,
                Some(line),
                format!("expected finite numbers \"x,z\", found \"{s}\""),
            ));
        }
        points.push([x, z]);
        lines.push(line);
    }
    if let Some(fault) = polyline_fault(&points) {
        let at = |i: usize| format!("line {}", lines[i]);
        let line = lines.get(fault.first_point()).copied();
        return Err(GeometryError::new(&file, line, fault.describe(&points, at)));
    }
    Ok(points)
}

fn is_header(s: &str) -> bool {
    let cols: Vec<&str> = s.split(',').map(str::trim).collect();
    matches!(cols[..], ["x", "z"] | ["x_m", "z_m"])
}

/// Checks a 2D polyline held in memory: at least two points, finite coordinates, no point
/// equal to the one before, no segment folding back onto the one before, and no two other
/// segments that cross or touch (a polyline whose last point is its first is closed, and its
/// first and last segments then meet there legitimately). Points are named by 0-based index.
///
/// The crossing test compares the segments whose x ranges overlap, after sorting them by
/// their smallest x, so a beach profile (x increasing) costs O(n log n).
pub fn check_polyline(points: &[[f64; 2]]) -> Result<(), GeometryError> {
    if let Some(i) = points
        .iter()
        .position(|p| !p[0].is_finite() || !p[1].is_finite())
    {
        return Err(GeometryError::bare(format!(
            "point {i}: expected finite coordinates, found {:?}",
            points[i]
        )));
    }
    match polyline_fault(points) {
        None => Ok(()),
        Some(fault) => Err(GeometryError::bare(
            fault.describe(points, |i| format!("point {i}")),
        )),
    }
}

/// What is wrong with a polyline of finite points.
#[derive(Clone, Copy, Debug, PartialEq)]
enum PolylineFault {
    /// Fewer than two points (the count).
    TooFew(usize),
    /// Point `i` equals point `i - 1`.
    Duplicate(usize),
    /// Segment `i` (points `i`, `i + 1`) runs back along segment `i - 1`.
    FoldsBack(usize),
    /// Segments `a < b`, not adjacent, meet at the point.
    Crossing(usize, usize, [f64; 2]),
}

impl PolylineFault {
    /// The point whose line an error in a file should carry.
    fn first_point(self) -> usize {
        match self {
            PolylineFault::TooFew(_) => usize::MAX,
            PolylineFault::Duplicate(i) | PolylineFault::FoldsBack(i) => i,
            PolylineFault::Crossing(_, b, _) => b,
        }
    }

    /// The message; `at(i)` names point `i` (`line 7`, `point 3`).
    fn describe(self, p: &[[f64; 2]], at: impl Fn(usize) -> String) -> String {
        let seg = |i: usize| {
            format!(
                "the segment from {} ({}) to {} ({})",
                at(i),
                fmt_point(p[i]),
                at(i + 1),
                fmt_point(p[i + 1])
            )
        };
        match self {
            PolylineFault::TooFew(n) => {
                format!("expected a polyline of at least 2 points, found {n}")
            }
            PolylineFault::Duplicate(i) => format!(
                "expected a point different from the one before, found ({}) again ({} repeats {})",
                fmt_point(p[i]),
                at(i),
                at(i - 1)
            ),
            PolylineFault::FoldsBack(i) => format!(
                "the polyline folds back on itself: {} runs back along {}",
                seg(i),
                seg(i - 1)
            ),
            PolylineFault::Crossing(a, b, x) => format!(
                "the polyline crosses itself: {} meets {} at ({})",
                seg(b),
                seg(a),
                fmt_point(x)
            ),
        }
    }
}

fn fmt_point(p: [f64; 2]) -> String {
    format!("{}, {}", p[0], p[1])
}

/// The first fault of a polyline of finite points: too few points, then the first
/// duplicate, the first fold, and the crossing with the smallest pair of segment indices.
fn polyline_fault(p: &[[f64; 2]]) -> Option<PolylineFault> {
    if p.len() < 2 {
        return Some(PolylineFault::TooFew(p.len()));
    }
    if let Some(i) = (1..p.len()).find(|&i| p[i] == p[i - 1]) {
        return Some(PolylineFault::Duplicate(i));
    }
    let nseg = p.len() - 1;
    if let Some(i) = (1..nseg).find(|&i| {
        let (d0, d1) = (sub(p[i], p[i - 1]), sub(p[i + 1], p[i]));
        cross(d0, d1) == 0.0 && dot(d0, d1) < 0.0
    }) {
        return Some(PolylineFault::FoldsBack(i));
    }
    let closed = p.len() > 3 && p[0] == p[nseg];
    let adjacent = |a: usize, b: usize| b == a + 1 || (closed && a == 0 && b == nseg - 1);
    // Sweep over x: segments sorted by their smallest x; each one is compared with the
    // following ones while their x ranges overlap.
    let xr = |i: usize| (p[i][0].min(p[i + 1][0]), p[i][0].max(p[i + 1][0]));
    let mut order: Vec<usize> = (0..nseg).collect();
    order.sort_by(|&a, &b| xr(a).0.total_cmp(&xr(b).0));
    let mut best: Option<(usize, usize, [f64; 2])> = None;
    for (k, &s) in order.iter().enumerate() {
        let s_hi = xr(s).1;
        for &t in &order[k + 1..] {
            if xr(t).0 > s_hi {
                break;
            }
            let (a, b) = (s.min(t), s.max(t));
            if adjacent(a, b) || best.is_some_and(|(ba, bb, _)| (ba, bb) <= (a, b)) {
                continue;
            }
            if let Some(x) = segments_meet(p[a], p[a + 1], p[b], p[b + 1]) {
                best = Some((a, b, x));
            }
        }
    }
    best.map(|(a, b, x)| PolylineFault::Crossing(a, b, x))
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Where the closed segments `pq` and `rs` meet, if they do: the crossing point, or for
/// segments that touch or overlap, a point they share.
fn segments_meet(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2]) -> Option<[f64; 2]> {
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| cross(sub(b, a), sub(c, a));
    let (o1, o2) = (orient(p, q, r), orient(p, q, s));
    let (o3, o4) = (orient(r, s, p), orient(r, s, q));
    // Point c on the closed segment ab, given that the three are collinear.
    let on = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        c[0] >= a[0].min(b[0])
            && c[0] <= a[0].max(b[0])
            && c[1] >= a[1].min(b[1])
            && c[1] <= a[1].max(b[1])
    };
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        let d = sub(q, p);
        let t = o3 / (o3 - o4);
        return Some([p[0] + t * d[0], p[1] + t * d[1]]);
    }
    [(o1, p, q, r), (o2, p, q, s), (o3, r, s, p), (o4, r, s, q)]
        .into_iter()
        .find(|&(o, a, b, c)| o == 0.0 && on(a, b, c))
        .map(|(_, _, _, c)| c)
}

/// Reads a triangle mesh from an ASCII or binary STL file (coordinates in metres), with the
/// `stl_io` crate, and welds its vertices: corners with identical coordinates become one
/// vertex (`-0` and `0` count as identical), so that [`check_closed`] can see shared edges.
/// Every triangle must pass [`check_triangles`] (non-degenerate, finite).
///
/// A binary file is recognised by its size (84 bytes plus 50 per triangle, as its header
/// counts), even when its 80-byte header begins with `solid` as some exporters write it;
/// anything else is read as ASCII. The errors of the ASCII reader carry the line of the facet
/// where it stopped.
pub fn read_stl(path: impl AsRef<Path>) -> Result<TriMesh, GeometryError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let mut bytes = std::fs::read(path)
        .map_err(|e| GeometryError::new(&file, None, format!("cannot read the file: {e}")))?;
    let binary = is_binary_stl(&bytes);
    if binary && bytes.starts_with(b"solid") {
        // stl_io takes any file that starts with "solid " for ASCII; this one is binary.
        bytes[..5].copy_from_slice(b"SOLID");
    } else if !binary && bytes.starts_with(b"solid") && bytes.get(5) != Some(&b' ') {
        // An unnamed solid (`solid` alone on its line): stl_io wants "solid " to see ASCII.
        bytes.insert(5, b' ');
    }
    if !binary && !bytes.starts_with(b"solid") {
        let msg = if bytes.len() >= 84 {
            let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]);
            format!(
                "expected an STL file: not ASCII (it does not start with \"solid\") and not \
                 binary (its header counts {n} triangles, which take {} bytes, but the file \
                 has {})",
                84 + 50 * u64::from(n),
                bytes.len()
            )
        } else {
            format!(
                "expected an STL file: not ASCII (it does not start with \"solid\") and too \
                 short for binary STL ({} bytes, at least 84 needed)",
                bytes.len()
            )
        };
        return Err(GeometryError::new(&file, None, msg));
    }
    let mut cursor = Cursor::new(&bytes[..]);
    let reader = stl_io::create_stl_reader(&mut cursor)
        .map_err(|e| GeometryError::new(&file, Some(1), format!("expected an STL header: {e}")))?;
    let mut welder = Welder::default();
    let mut triangles = Vec::new();
    for (k, t) in reader.enumerate() {
        let t = t.map_err(|e| {
            if binary {
                GeometryError::new(&file, None, format!("triangle {k} (0-based): {e}"))
            } else {
                GeometryError::new(
                    &file,
                    Some(ascii_facet_line(&bytes, k)),
                    format!("facet {k} (0-based), which starts on this line: {e}"),
                )
            }
        })?;
        triangles.push(t.vertices.map(|v| welder.index(v.0.map(f64::from))));
    }
    if triangles.is_empty() {
        return Err(GeometryError::new(
            &file,
            None,
            "expected at least one triangle, found none",
        ));
    }
    let mesh = TriMesh {
        vertices: welder.vertices,
        triangles,
    };
    check_triangles(&mesh).map_err(|e| e.in_file(&file))?;
    Ok(mesh)
}

/// A file is binary STL when its size is exactly what its triangle count says.
fn is_binary_stl(bytes: &[u8]) -> bool {
    bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]);
        bytes.len() as u64 == 84 + 50 * u64::from(n)
    }
}

/// The 1-based line where facet `k` (0-based) of an ASCII STL starts: the first non-blank
/// line after the header and `k` `endfacet` lines, or the last line if there is none (the
/// reader then stopped at the end of the file).
fn ascii_facet_line(bytes: &[u8], k: usize) -> usize {
    let text = String::from_utf8_lossy(bytes);
    let mut last = 1;
    let mut ends = 0;
    for (i, line) in text.lines().enumerate().skip(1) {
        last = i + 1;
        let Some(first) = line.split_whitespace().next() else {
            continue;
        };
        if ends == k {
            return i + 1;
        }
        if first == "endfacet" {
            ends += 1;
        }
    }
    last
}

/// Merges corners with identical coordinates into one vertex.
#[derive(Default)]
struct Welder {
    vertices: Vec<[f64; 3]>,
    index: HashMap<[u64; 3], u32>,
}

impl Welder {
    fn index(&mut self, v: [f64; 3]) -> u32 {
        // `+ 0.0` turns -0 into +0, so both weld.
        let v = v.map(|c| c + 0.0);
        let next = self.vertices.len() as u32;
        let k = *self.index.entry(v.map(f64::to_bits)).or_insert(next);
        if k == next {
            self.vertices.push(v);
        }
        k
    }
}

/// Largest `|(b - a) x (c - a)| / L^2` (`L` the longest edge) of a triangle counted as
/// degenerate: zero area to the precision of the single-precision coordinates of STL.
pub const DEGENERATE_RATIO: f64 = 1e-7;

/// Checks every triangle of a mesh held in memory: vertex indices in range, finite
/// positions, and a non-zero area (twice the area at least [`DEGENERATE_RATIO`] times the
/// square of the longest edge). Triangles are named by 0-based index.
pub fn check_triangles(mesh: &TriMesh) -> Result<(), GeometryError> {
    let n = mesh.vertices.len();
    for (k, t) in mesh.triangles.iter().enumerate() {
        if let Some(&v) = t.iter().find(|&&v| v as usize >= n) {
            return Err(GeometryError::bare(format!(
                "triangle {k}: expected vertex indices below {n}, found {v}"
            )));
        }
        let [a, b, c] = t.map(|v| mesh.vertices[v as usize]);
        if [a, b, c].iter().flatten().any(|x| !x.is_finite()) {
            return Err(GeometryError::bare(format!(
                "triangle {k}: expected finite vertex coordinates, found {a:?}, {b:?}, {c:?}"
            )));
        }
        let (ab, ac, bc) = (sub3(b, a), sub3(c, a), sub3(c, b));
        let l2 = norm2(ab).max(norm2(ac)).max(norm2(bc));
        let twice_area = norm2(cross3(ab, ac)).sqrt();
        if twice_area <= DEGENERATE_RATIO * l2 {
            return Err(GeometryError::bare(format!(
                "triangle {k}: expected a triangle of non-zero area, found a degenerate one \
                 with corners {a:?}, {b:?}, {c:?}"
            )));
        }
    }
    Ok(())
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm2(a: [f64; 3]) -> f64 {
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
}

/// Checks that a mesh is closed (watertight): every edge is shared by exactly two
/// triangles. The error names the first open edge in triangle order (the positions of its
/// two vertices and how many triangles use it) and how many edges are open. The vertices
/// must be welded, as [`read_stl`] leaves them. Orientation is not checked.
pub fn check_closed(mesh: &TriMesh) -> Result<(), GeometryError> {
    let edge = |t: &[u32; 3], i: usize| {
        let (a, b) = (t[i], t[(i + 1) % 3]);
        (a.min(b), a.max(b))
    };
    let mut uses: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &mesh.triangles {
        for i in 0..3 {
            *uses.entry(edge(t, i)).or_insert(0) += 1;
        }
    }
    let open = uses.values().filter(|&&n| n != 2).count();
    if open == 0 {
        return Ok(());
    }
    let (k, e, n) = mesh
        .triangles
        .iter()
        .enumerate()
        .flat_map(|(k, t)| (0..3).map(move |i| (k, edge(t, i))))
        .map(|(k, e)| (k, e, uses[&e]))
        .find(|&(_, _, n)| n != 2)
        .expect("an open edge exists");
    let pos = |v: u32| {
        mesh.vertices
            .get(v as usize)
            .copied()
            .unwrap_or([f64::NAN; 3])
    };
    Err(GeometryError::bare(format!(
        "expected a closed mesh (every edge shared by exactly two triangles), found {open} \
         open edge{}; the first, of triangle {k}, from {:?} to {:?}, is used by {n} \
         triangle{}",
        if open == 1 { "" } else { "s" },
        pos(e.0),
        pos(e.1),
        if n == 1 { "" } else { "s" },
    )))
}
