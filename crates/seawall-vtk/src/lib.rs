//! VTK XML output for ParaView.
//!
//! This crate knows nothing about the simulation: it writes point clouds with named
//! point arrays as `.vtu` files (VTK XML `UnstructuredGrid`, one `VTK_VERTEX` cell per
//! point), body surfaces as `.vtp` files (VTK XML `PolyData`, see [`Surface`]) and keeps
//! `.pvd` time collections of either up to date. Every file is written atomically
//! (temporary file, fsync, rename), so a reader never sees a half-written file.
//!
//! `.vtu` and `.vtp` encoding (`.vtp` produced by `vtkio`, `.vtu` streamed by the `vtu` module in the
//! same form): inline base64 `binary` data arrays, no
//! compression, `byte_order="LittleEndian"`, `header_type="UInt64"`, file format version 1.0.
//! Points are `Float64`, [`ArrayData::Scalars`]/[`ArrayData::Vectors3`] are `Float64`,
//! [`ArrayData::Ints`] are `Int64`, so values round-trip bit for bit; `.vtp` connectivity
//! and offsets are `UInt64`.

use std::borrow::Cow;
use std::ffi::OsString;
use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use vtkio::model::{Attributes, ByteOrder, DataSet, PolyDataPiece, Version, VertexNumbers};

mod vtu;

/// Path of the temporary file used by [`write_atomic`]: `path` with ".tmp" appended.
pub fn tmp_path(path: &Path) -> PathBuf {
    let mut s: OsString = path.as_os_str().to_owned();
    s.push(".tmp");
    PathBuf::from(s)
}

/// Atomically write bytes: write `path` + ".tmp" (same directory), fsync, rename over `path`.
///
/// Readers of `path` see either the old content or the complete new content. On error the
/// temporary file is removed (best effort) and `path` is left untouched. On Unix the
/// containing directory is also fsynced after the rename (best effort) so the rename is durable.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// Atomically write what `fill` writes, as [`write_atomic`] does, through a buffered
/// writer on the temporary file: a large document is streamed to disk, never held in
/// memory whole.
pub fn write_atomic_with(
    path: &Path,
    fill: impl FnOnce(&mut BufWriter<File>) -> io::Result<()>,
) -> io::Result<()> {
    let tmp = tmp_path(path);
    let result = (|| {
        let mut w = BufWriter::new(File::create(&tmp)?);
        fill(&mut w)?;
        let f = w.into_inner().map_err(io::IntoInnerError::into_error)?;
        f.sync_all()?;
        drop(f);
        fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        // Name the file: "No space left on device" alone does not say what was lost.
        return Err(io::Error::new(e.kind(), format!("{}: {e}", path.display())));
    }
    #[cfg(unix)]
    {
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if let Ok(d) = File::open(dir) {
            let _ = d.sync_all();
        }
    }
    Ok(())
}

/// Data of one point array: borrowed or owned values (encoded where they lie, without a
/// copy), or a function of the point's index computed as the file is written (a 2D vector
/// padded to 3D, a pressure from a density), so that the frame holds no array for it.
#[derive(Clone)]
pub enum ArrayData<'a> {
    /// One `f64` per point (written as `Float64`, 1 component).
    Scalars(Cow<'a, [f64]>),
    /// One 3-vector per point (written as `Float64`, 3 components).
    Vectors3(Cow<'a, [[f64; 3]]>),
    /// One integer per point (written as `Int64`, 1 component).
    Ints(Cow<'a, [i64]>),
    /// `len` values `f(i)`, written as [`ArrayData::Scalars`].
    ScalarsOf(usize, &'a (dyn Fn(usize) -> f64 + Sync)),
    /// `len` 3-vectors `f(i)`, written as [`ArrayData::Vectors3`].
    Vectors3Of(usize, &'a (dyn Fn(usize) -> [f64; 3] + Sync)),
}

impl std::fmt::Debug for ArrayData<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArrayData::Scalars(v) => f.debug_tuple("Scalars").field(v).finish(),
            ArrayData::Vectors3(v) => f.debug_tuple("Vectors3").field(v).finish(),
            ArrayData::Ints(v) => f.debug_tuple("Ints").field(v).finish(),
            ArrayData::ScalarsOf(n, _) => write!(f, "ScalarsOf({n}, ..)"),
            ArrayData::Vectors3Of(n, _) => write!(f, "Vectors3Of({n}, ..)"),
        }
    }
}

impl ArrayData<'_> {
    /// Number of tuples (points) in this array.
    pub fn len(&self) -> usize {
        match self {
            ArrayData::Scalars(v) => v.len(),
            ArrayData::Vectors3(v) => v.len(),
            ArrayData::Ints(v) => v.len(),
            ArrayData::ScalarsOf(n, _) | ArrayData::Vectors3Of(n, _) => *n,
        }
    }

    /// Whether it holds 3-vectors.
    fn is_vectors(&self) -> bool {
        matches!(self, ArrayData::Vectors3(_) | ArrayData::Vectors3Of(..))
    }

    /// Whether the array holds no tuples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A named point array.
#[derive(Clone, Debug)]
pub struct PointArray<'a> {
    /// Array name as shown in ParaView (plain text, no XML escaping needed).
    pub name: &'a str,
    /// The values, one tuple per point.
    pub data: ArrayData<'a>,
}

fn invalid_input(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

/// Check that every array has one tuple per point and a unique, non-empty name.
fn check_vtu(n: usize, arrays: &[PointArray<'_>]) -> io::Result<()> {
    // VTK readers take NumberOfPoints / NumberOfCells as 32-bit counts.
    if u32::try_from(n).is_err() {
        return Err(invalid_input(format!("too many points for a .vtu: {n}")));
    }
    for (i, a) in arrays.iter().enumerate() {
        if a.data.len() != n {
            return Err(invalid_input(format!(
                "point array {:?} has {} tuples, expected {n} (one per point)",
                a.name,
                a.data.len()
            )));
        }
        if a.name.is_empty() {
            return Err(invalid_input(format!("point array #{i} has an empty name")));
        }
        if arrays[..i].iter().any(|b| b.name == a.name) {
            return Err(invalid_input(format!(
                "duplicate point array name {:?}",
                a.name
            )));
        }
    }
    Ok(())
}

/// Write one inline data set to `w` as a VTK XML document (see the crate docs for the
/// encoding).
fn write_xml(data: DataSet, w: &mut impl Write) -> io::Result<()> {
    let vtk = vtkio::Vtk {
        version: Version::new_xml(1, 0),
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        data,
        file_path: None,
    };
    w.write_all(b"<?xml version=\"1.0\"?>\n")?;
    vtk.write_xml(&mut *w).map_err(io::Error::from)?;
    w.write_all(b"\n")
}

/// Write a .vtu (VTK XML UnstructuredGrid) holding the points as VTK_VERTEX cells,
/// with the given point arrays, atomically. Points are 3-vectors ([`ArrayData::Vectors3`]
/// or [`ArrayData::Vectors3Of`]; a 2D case passes z = 0).
///
/// Every array must have exactly one tuple per point and a unique, non-empty name, and the
/// points must be 3-vectors; otherwise an [`io::ErrorKind::InvalidInput`] error is returned
/// and nothing is written. The arrays are encoded from where they are and streamed to the
/// file.
pub fn write_vtu(
    path: &Path,
    points: ArrayData<'_>,
    arrays: Vec<PointArray<'_>>,
) -> io::Result<()> {
    if !points.is_vectors() {
        return Err(invalid_input("the points of a .vtu are 3-vectors".into()));
    }
    check_vtu(points.len(), &arrays)?;
    write_atomic_with(path, |w| vtu::write(w, &points, &arrays))
}

/// A body surface in world coordinates, written by [`write_vtp`] as VTK XML `PolyData`.
///
/// Cells refer to points by their index in [`points`](Self::points).
///
/// - A 2D body is a closed outline: one entry in [`lines`](Self::lines) (a VTK poly line)
///   listing the outline's vertices with the first index repeated at the end, e.g.
///   `[0, 1, 2, 3, 0]` for a square. A line rather than a polygon because ParaView draws a
///   line as the outline in every representation (`Surface`, `Wireframe`, `Points`), in its
///   own colour on top of the particles in the same `z = 0` plane, whereas a polygon is a
///   filled face that covers the particles near the body and whose edges show only in the
///   `Wireframe` and `Surface With Edges` representations.
/// - A 3D body is a closed surface: triangles (or other planar polygons) in
///   [`polygons`](Self::polygons), listed counter-clockwise seen from outside so that
///   ParaView's normals point out of the body.
///
/// A surface may hold both kinds of cell; either list may be empty.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Surface {
    /// Vertex positions in world coordinates (a 2D body passes z = 0).
    pub points: Vec<[f64; 3]>,
    /// Poly lines, each at least 2 point indices; a closed outline repeats its first index last.
    pub lines: Vec<Vec<u32>>,
    /// Polygons (VTK `Polys`), each at least 3 point indices; triangles for a 3D body.
    pub polygons: Vec<Vec<u32>>,
}

/// Check the cells of one kind (`what`: "line" or "polygon") and flatten them into
/// VTK XML topology; `None` when there are no such cells.
fn topology(
    cells: &[Vec<u32>],
    what: &str,
    min_len: usize,
    num_points: usize,
) -> io::Result<Option<VertexNumbers>> {
    // vtkio stores NumberOfLines / NumberOfPolys as u32 and panics beyond that.
    if u32::try_from(cells.len()).is_err() {
        return Err(invalid_input(format!(
            "too many {what}s for a .vtp: {}",
            cells.len()
        )));
    }
    if cells.is_empty() {
        return Ok(None);
    }
    let mut connectivity = Vec::with_capacity(cells.iter().map(Vec::len).sum());
    let mut offsets = Vec::with_capacity(cells.len());
    for (i, cell) in cells.iter().enumerate() {
        if cell.len() < min_len {
            return Err(invalid_input(format!(
                "{what} #{i} has {} point indices, expected at least {min_len}",
                cell.len()
            )));
        }
        if let Some(&k) = cell.iter().find(|&&k| k as usize >= num_points) {
            return Err(invalid_input(format!(
                "{what} #{i} refers to point {k}, but the surface has {num_points} points"
            )));
        }
        connectivity.extend(cell.iter().map(|&k| u64::from(k)));
        offsets.push(connectivity.len() as u64);
    }
    Ok(Some(VertexNumbers::XML {
        connectivity,
        offsets,
    }))
}

/// The surface as a `.vtp` data set, checked (see the crate docs for the encoding).
fn vtp_data_set(surface: &Surface) -> io::Result<DataSet> {
    let n = surface.points.len();
    // vtkio leaves out NumberOfPoints="0", and VTK's reader then rejects the piece.
    if n == 0 {
        return Err(invalid_input(
            "a .vtp surface needs at least one point".into(),
        ));
    }
    // vtkio stores NumberOfPoints as u32 and panics beyond that.
    if u32::try_from(n).is_err() {
        return Err(invalid_input(format!("too many points for a .vtp: {n}")));
    }
    let lines = topology(&surface.lines, "line", 2, n)?;
    let polys = topology(&surface.polygons, "polygon", 3, n)?;
    let piece = PolyDataPiece {
        points: surface.points.as_flattened().to_vec().into(),
        verts: None,
        lines,
        polys,
        strips: None,
        data: Attributes::new(),
    };
    Ok(DataSet::inline(piece))
}

/// Write a .vtp (VTK XML PolyData) holding a body [`Surface`], atomically.
///
/// The surface must have at least one point (VTK cannot read an empty `.vtp` written by
/// vtkio), every line at least 2 and every polygon at least 3 point indices, all below
/// the number of points; otherwise an [`io::ErrorKind::InvalidInput`] error is returned and
/// nothing is written. A failed write names `path` in its error, as [`write_atomic`] does.
pub fn write_vtp(path: &Path, surface: &Surface) -> io::Result<()> {
    let data = vtp_data_set(surface)?;
    write_atomic_with(path, |w| write_xml(data, w))
}

/// A ParaView .pvd time collection, written by hand (not via vtkio), rewritten atomically
/// after each added frame so the file on disk is always complete and valid XML.
///
/// The entries may name any VTK XML files: `.vtu` frames (`frames/run.pvd`) or `.vtp`
/// body surfaces (`bodies/<name>.pvd`).
#[derive(Clone, Debug)]
pub struct PvdCollection {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

/// Format a time so that parsing it back (C `strtod`, Python `float`, Rust `parse`) gives
/// the identical `f64`: shortest round-trip digits, scientific notation for very small or
/// very large magnitudes.
fn fmt_time(t: f64) -> String {
    let a = t.abs();
    if t == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{t}")
    } else {
        format!("{t:e}")
    }
}

/// Minimal XML attribute escaping (file names are expected to be plain anyway).
fn xml_attr_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

impl PvdCollection {
    /// Create an empty collection that will be written to `path`. Nothing is written
    /// until the first [`push`](Self::push).
    pub fn new(path: PathBuf) -> Self {
        Self {
            path,
            entries: Vec::new(),
        }
    }

    /// A collection continuing with `entries` (a restarted run): the file is rewritten at
    /// once with exactly these entries, dropping any written after them.
    pub fn resume(path: PathBuf, entries: Vec<(f64, String)>) -> io::Result<Self> {
        if let Some((t, _)) = entries.iter().find(|(t, _)| !t.is_finite()) {
            return Err(invalid_input(format!("non-finite .pvd timestep {t}")));
        }
        let pvd = Self { path, entries };
        write_atomic(&pvd.path, pvd.to_xml().as_bytes())?;
        Ok(pvd)
    }

    /// Path of the .pvd file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Append a dataset entry (timestep = physical time, file relative to the .pvd's folder) and rewrite the file.
    ///
    /// A non-finite `time` is rejected with [`io::ErrorKind::InvalidInput`]. If the write
    /// fails the entry is not kept, so memory and disk stay in agreement.
    pub fn push(&mut self, time: f64, file: &str) -> io::Result<()> {
        if !time.is_finite() {
            return Err(invalid_input(format!("non-finite .pvd timestep {time}")));
        }
        self.entries.push((time, file.to_owned()));
        let result = write_atomic(&self.path, self.to_xml().as_bytes());
        if result.is_err() {
            self.entries.pop();
        }
        result
    }

    /// The entries pushed so far, as (time, file relative to the .pvd's folder).
    pub fn entries(&self) -> &[(f64, String)] {
        &self.entries
    }

    /// The .pvd document for the current entries.
    fn to_xml(&self) -> String {
        let mut s = String::from(
            "<?xml version=\"1.0\"?>\n\
             <VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n\
             \x20 <Collection>\n",
        );
        for (t, f) in &self.entries {
            s.push_str(&format!(
                "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                fmt_time(*t),
                xml_attr_escape(f)
            ));
        }
        s.push_str("  </Collection>\n</VTKFile>\n");
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vtkio::model::{Attribute, CellType, IOBuffer, UnstructuredGridPiece};

    fn read_piece(path: &Path) -> UnstructuredGridPiece {
        let vtk = vtkio::Vtk::import(path).expect("vtkio reads the .vtu back");
        match vtk.data {
            DataSet::UnstructuredGrid { mut pieces, .. } => {
                assert_eq!(pieces.len(), 1);
                match pieces.remove(0) {
                    vtkio::model::Piece::Inline(p) => *p,
                    other => panic!("unexpected piece {other:?}"),
                }
            }
            other => panic!("not an UnstructuredGrid: {other:?}"),
        }
    }

    fn array<'a>(piece: &'a UnstructuredGridPiece, name: &str) -> &'a vtkio::model::DataArray {
        piece
            .data
            .point
            .iter()
            .find_map(|a| match a {
                Attribute::DataArray(d) if d.name == name => Some(d),
                _ => None,
            })
            .unwrap_or_else(|| panic!("array {name} missing"))
    }

    #[test]
    fn vtu_round_trips_through_vtkio() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("frame.vtu");
        let points = [
            [0.0, 0.0, 0.0],
            [1.0 / 3.0, -2.5e-300, 7.0],
            [f64::MAX, f64::MIN_POSITIVE, -0.0],
        ];
        let density = [1000.0, 999.123_456_789_012_3, 1e-17];
        let velocity = [[0.1, 0.2, 0.3], [-1.0, 0.0, 1.0 / 7.0], [3.0, 2.0, 1.0]];
        let ids = [i64::MIN, 0, i64::MAX];
        write_vtu(
            &path,
            ArrayData::Vectors3(Cow::Borrowed(&points)),
            vec![
                PointArray {
                    name: "density",
                    data: ArrayData::Scalars(Cow::Borrowed(&density)),
                },
                PointArray {
                    name: "velocity",
                    data: ArrayData::Vectors3(Cow::Borrowed(&velocity)),
                },
                PointArray {
                    name: "id",
                    data: ArrayData::Ints(Cow::Borrowed(&ids)),
                },
            ],
        )
        .unwrap();
        assert!(!tmp_path(&path).exists());
        let text = fs::read_to_string(&path).unwrap();
        assert!(text.contains("type=\"UnstructuredGrid\""), "{text}");
        assert!(text.contains("format=\"binary\""), "{text}");

        let piece = read_piece(&path);
        assert_eq!(piece.num_points(), 3);
        match &piece.points {
            IOBuffer::F64(v) => {
                let got: Vec<u64> = v.iter().map(|x| x.to_bits()).collect();
                let want: Vec<u64> = points.as_flattened().iter().map(|x| x.to_bits()).collect();
                assert_eq!(got, want);
            }
            other => panic!("points not Float64: {other:?}"),
        }
        assert_eq!(piece.cells.num_cells(), 3);
        assert!(piece.cells.types.iter().all(|t| *t == CellType::Vertex));
        let (conn, offs) = piece.cells.cell_verts.clone().into_xml();
        assert_eq!(conn, vec![0, 1, 2]);
        assert_eq!(offs, vec![1, 2, 3]);

        let d = array(&piece, "density");
        assert_eq!(d.num_comp(), 1);
        assert_eq!(d.data, IOBuffer::F64(density.to_vec()));
        let v = array(&piece, "velocity");
        assert_eq!(v.num_comp(), 3);
        assert_eq!(v.data, IOBuffer::F64(velocity.as_flattened().to_vec()));
        let i = array(&piece, "id");
        assert_eq!(i.data, IOBuffer::I64(ids.to_vec()));
    }

    /// Arrays many times the encoder's piece (8 kB), whose lengths are not multiples of
    /// three bytes (base64's group), come back bit for bit, given or computed per point.
    #[test]
    fn large_vtu_round_trips_through_vtkio() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("large.vtu");
        let n = 5003;
        let point = |i: usize| [i as f64 * 0.1, (i as f64).sin(), -1.0 / (1.0 + i as f64)];
        let pressure = |i: usize| (i as f64).sqrt() * 1e3;
        let ids: Vec<i64> = (0..n as i64).map(|i| i * 7 - 9).collect();
        let velocity: Vec<[f64; 3]> = (0..n).map(|i| [1.0, i as f64, 0.0]).collect();
        write_vtu(
            &path,
            ArrayData::Vectors3Of(n, &point),
            vec![
                PointArray {
                    name: "pressure",
                    data: ArrayData::ScalarsOf(n, &pressure),
                },
                PointArray {
                    name: "id",
                    data: ArrayData::Ints(Cow::Borrowed(&ids)),
                },
                PointArray {
                    name: "velocity",
                    data: ArrayData::Vectors3(Cow::Borrowed(&velocity)),
                },
            ],
        )
        .unwrap();
        let piece = read_piece(&path);
        let points: Vec<f64> = (0..n).flat_map(point).collect();
        assert_eq!(piece.points, IOBuffer::F64(points));
        let p: Vec<f64> = (0..n).map(pressure).collect();
        assert_eq!(array(&piece, "pressure").data, IOBuffer::F64(p));
        assert_eq!(array(&piece, "id").data, IOBuffer::I64(ids));
        let v = array(&piece, "velocity");
        assert_eq!(v.num_comp(), 3);
        assert_eq!(v.data, IOBuffer::F64(velocity.as_flattened().to_vec()));
        let (conn, offs) = piece.cells.cell_verts.clone().into_xml();
        assert_eq!(conn, (0..n as u64).collect::<Vec<_>>());
        assert_eq!(offs, (1..=n as u64).collect::<Vec<_>>());
        assert_eq!(piece.cells.types.len(), n);
        // Points that are not 3-vectors are refused before anything is written.
        let bad = dir.path().join("bad.vtu");
        let err = write_vtu(&bad, ArrayData::ScalarsOf(n, &pressure), vec![]).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        assert!(!bad.exists() && !tmp_path(&bad).exists());
    }

    #[test]
    fn vtu_with_no_points_and_no_arrays() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("empty.vtu");
        write_vtu(&path, ArrayData::Vectors3(Cow::Borrowed(&[])), vec![]).unwrap();
        let piece = read_piece(&path);
        assert_eq!(piece.num_points(), 0);
        assert_eq!(piece.cells.num_cells(), 0);
    }

    #[test]
    fn vtu_rejects_bad_arrays_and_writes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.vtu");
        let pts = [[0.0; 3]; 2];
        let short = [1.0];
        let err = write_vtu(
            &path,
            ArrayData::Vectors3(Cow::Borrowed(&pts)),
            vec![PointArray {
                name: "p",
                data: ArrayData::Scalars(Cow::Borrowed(&short)),
            }],
        )
        .unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        let ok = [1.0, 2.0];
        let a = PointArray {
            name: "p",
            data: ArrayData::Scalars(Cow::Borrowed(&ok)),
        };
        let err = write_vtu(
            &path,
            ArrayData::Vectors3(Cow::Borrowed(&pts)),
            vec![a.clone(), a],
        )
        .unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        assert!(!path.exists());
        assert!(!tmp_path(&path).exists());
    }

    #[test]
    fn pvd_after_two_pushes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.pvd");
        let mut pvd = PvdCollection::new(path.clone());
        assert!(pvd.entries().is_empty());
        assert!(!path.exists());
        pvd.push(0.0, "frame_00000.vtu").unwrap();
        let t1 = 0.1 + 0.2; // 0.30000000000000004, needs all 17 digits
        pvd.push(t1, "frame_00001.vtu").unwrap();
        assert_eq!(
            pvd.entries(),
            &[
                (0.0, "frame_00000.vtu".to_string()),
                (t1, "frame_00001.vtu".to_string())
            ]
        );
        let text = fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "<?xml version=\"1.0\"?>\n\
             <VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  \
             <Collection>\n    \
             <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"frame_00000.vtu\"/>\n    \
             <DataSet timestep=\"0.30000000000000004\" group=\"\" part=\"0\" file=\"frame_00001.vtu\"/>\n  \
             </Collection>\n\
             </VTKFile>\n"
        );
        assert!(!tmp_path(&path).exists());
        assert_eq!(
            pvd.push(f64::NAN, "x.vtu").unwrap_err().kind(),
            io::ErrorKind::InvalidInput
        );
        assert_eq!(pvd.entries().len(), 2);
    }

    #[test]
    fn pvd_times_round_trip() {
        for t in [
            0.0,
            1e-300,
            1.5e-5,
            2.5e-4,
            0.1,
            1.0 / 3.0,
            12345.678,
            1e15,
            6.02e23,
        ] {
            let s = fmt_time(t);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), t.to_bits(), "{s}");
            assert!(s.len() < 30, "{s}");
        }
    }

    fn read_poly_piece(path: &Path) -> PolyDataPiece {
        let vtk = vtkio::Vtk::import(path).expect("vtkio reads the .vtp back");
        match vtk.data {
            DataSet::PolyData { mut pieces, .. } => {
                assert_eq!(pieces.len(), 1);
                match pieces.remove(0) {
                    vtkio::model::Piece::Inline(p) => *p,
                    other => panic!("unexpected piece {other:?}"),
                }
            }
            other => panic!("not a PolyData: {other:?}"),
        }
    }

    fn point_bits(buf: &IOBuffer) -> Vec<u64> {
        match buf {
            IOBuffer::F64(v) => v.iter().map(|x| x.to_bits()).collect(),
            other => panic!("points not Float64: {other:?}"),
        }
    }

    /// The unit square with a corner at (0.5, 0.25) as a closed outline.
    fn square_outline() -> Surface {
        Surface {
            points: vec![
                [0.5, 0.25, 0.0],
                [1.5, 0.25, 0.0],
                [1.5, 1.25, 0.0],
                [0.5, 1.25, 0.0],
            ],
            lines: vec![vec![0, 1, 2, 3, 0]],
            polygons: Vec::new(),
        }
    }

    /// The unit cube: 8 corners, 12 triangles counter-clockwise seen from outside.
    fn cube() -> Surface {
        let points = (0..8)
            .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
            .collect();
        let polygons = [
            [0, 2, 1],
            [1, 2, 3], // z = 0
            [4, 5, 6],
            [5, 7, 6], // z = 1
            [0, 1, 4],
            [1, 5, 4], // y = 0
            [2, 6, 3],
            [3, 6, 7], // y = 1
            [0, 4, 2],
            [2, 4, 6], // x = 0
            [1, 3, 5],
            [3, 7, 5], // x = 1
        ]
        .iter()
        .map(|t| t.to_vec())
        .collect();
        Surface {
            points,
            lines: Vec::new(),
            polygons,
        }
    }

    #[test]
    fn vtp_square_outline_round_trips_through_vtkio() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("box.vtp");
        let surface = square_outline();
        write_vtp(&path, &surface).unwrap();
        assert!(!tmp_path(&path).exists());
        let text = fs::read_to_string(&path).unwrap();
        assert!(text.contains("type=\"PolyData\""), "{text}");
        assert!(text.contains("format=\"binary\""), "{text}");
        assert!(text.contains("NumberOfLines=\"1\""), "{text}");
        // vtkio leaves out zero counts and empty topologies; VTK reads them as 0.
        assert!(!text.contains("<Polys>"), "{text}");

        let piece = read_poly_piece(&path);
        assert_eq!(piece.num_points(), 4);
        let want: Vec<u64> = surface
            .points
            .as_flattened()
            .iter()
            .map(|x| x.to_bits())
            .collect();
        assert_eq!(point_bits(&piece.points), want);
        let (conn, offs) = piece.lines.expect("lines read back").into_xml();
        assert_eq!(conn, vec![0, 1, 2, 3, 0]);
        assert_eq!(offs, vec![5]);
        assert!(piece.polys.is_none());
        assert!(piece.verts.is_none());
        assert!(piece.strips.is_none());
    }

    #[test]
    fn vtp_cube_triangles_round_trip_through_vtkio() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("cube.vtp");
        let surface = cube();
        write_vtp(&path, &surface).unwrap();
        let piece = read_poly_piece(&path);
        assert_eq!(piece.num_points(), 8);
        let want: Vec<u64> = surface
            .points
            .as_flattened()
            .iter()
            .map(|x| x.to_bits())
            .collect();
        assert_eq!(point_bits(&piece.points), want);
        assert_eq!(piece.num_polys(), 12);
        let (conn, offs) = piece.polys.expect("polys read back").into_xml();
        let want_conn: Vec<u64> = surface
            .polygons
            .iter()
            .flatten()
            .map(|&k| u64::from(k))
            .collect();
        assert_eq!(conn, want_conn);
        assert_eq!(offs, (1..=12).map(|c| 3 * c).collect::<Vec<u64>>());
        assert!(piece.lines.is_none());
    }

    #[test]
    fn vtp_rejects_bad_cells_and_writes_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.vtp");
        let mut out_of_range = square_outline();
        out_of_range.lines[0][2] = 4;
        let mut short_line = square_outline();
        short_line.lines.push(vec![1]);
        let mut short_polygon = cube();
        short_polygon.polygons[11].pop();
        for (surface, what) in [
            (out_of_range, "line #0 refers to point 4"),
            (short_line, "line #1 has 1 point indices"),
            (short_polygon, "polygon #11 has 2 point indices"),
            (Surface::default(), "at least one point"),
        ] {
            let err = write_vtp(&path, &surface).unwrap_err();
            assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
            assert!(err.to_string().contains(what), "{err}");
        }
        assert!(!path.exists());
        assert!(!tmp_path(&path).exists());
    }

    #[test]
    fn vtp_error_names_the_unwritable_path() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("no_such_dir").join("box.vtp");
        let err = write_vtp(&path, &square_outline()).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::NotFound);
        assert!(
            err.to_string().contains(&path.display().to_string()),
            "{err}"
        );
    }

    #[test]
    fn pvd_lists_vtp_body_surfaces() {
        let dir = tempfile::tempdir().unwrap();
        let bodies = dir.path().join("bodies");
        fs::create_dir(&bodies).unwrap();
        let mut pvd = PvdCollection::new(bodies.join("box.pvd"));
        for (k, t) in [0.0, 0.05].into_iter().enumerate() {
            let name = format!("box_{k:05}.vtp");
            write_vtp(&bodies.join(&name), &square_outline()).unwrap();
            pvd.push(t, &name).unwrap();
        }
        let text = fs::read_to_string(pvd.path()).unwrap();
        assert!(
            text.contains("<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"box_00000.vtp\"/>"),
            "{text}"
        );
        assert!(
            text.contains(
                "<DataSet timestep=\"0.05\" group=\"\" part=\"0\" file=\"box_00001.vtp\"/>"
            ),
            "{text}"
        );
    }

    #[test]
    fn write_atomic_replaces_and_cleans_up() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        write_atomic(&path, b"first, longer content").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"first, longer content");
        write_atomic(&path, b"second").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"second");
        assert!(!tmp_path(&path).exists());
        let names: Vec<_> = fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![OsString::from("out.txt")]);
        assert_eq!(tmp_path(&path), dir.path().join("out.txt.tmp"));
        // Failure (missing directory) leaves nothing behind.
        let bad = dir.path().join("no_such_dir").join("f");
        assert!(write_atomic(&bad, b"x").is_err());
    }

    /// Writes a fake run directory for `.ci/vtk_readback.py` to the folder named by
    /// `SEAWALL_VTK_READBACK_DIR`: `frames/run.pvd`, three frames, `summary.json`.
    /// Run with `cargo test -p seawall-vtk -- --ignored readback_fixture`.
    #[test]
    #[ignore = "writes a fixture to $SEAWALL_VTK_READBACK_DIR for .ci/vtk_readback.py"]
    fn readback_fixture() {
        let root = PathBuf::from(
            std::env::var_os("SEAWALL_VTK_READBACK_DIR").expect("set SEAWALL_VTK_READBACK_DIR"),
        );
        let frames = root.join("frames");
        fs::create_dir_all(&frames).unwrap();
        let n = 50usize;
        let mut pvd = PvdCollection::new(frames.join("run.pvd"));
        for k in 0..3usize {
            let pts: Vec<[f64; 3]> = (0..n)
                .map(|i| [i as f64 * 0.01, (k * i) as f64 * 1e-3, 0.0])
                .collect();
            let vel: Vec<[f64; 3]> = (0..n).map(|i| [i as f64, -(k as f64), 0.0]).collect();
            let rho: Vec<f64> = (0..n).map(|i| 1000.0 + i as f64 * 0.5).collect();
            let p: Vec<f64> = rho.iter().map(|r| (r - 1000.0) * 10.0).collect();
            let ids: Vec<i64> = (0..n as i64).collect();
            let name = format!("frame_{k:05}.vtu");
            write_vtu(
                &frames.join(&name),
                ArrayData::Vectors3(Cow::Borrowed(&pts)),
                vec![
                    PointArray {
                        name: "velocity",
                        data: ArrayData::Vectors3(Cow::Borrowed(&vel)),
                    },
                    PointArray {
                        name: "density",
                        data: ArrayData::Scalars(Cow::Borrowed(&rho)),
                    },
                    PointArray {
                        name: "pressure",
                        data: ArrayData::Scalars(Cow::Borrowed(&p)),
                    },
                    PointArray {
                        name: "id",
                        data: ArrayData::Ints(Cow::Borrowed(&ids)),
                    },
                ],
            )
            .unwrap();
            pvd.push(k as f64 * 0.05, &name).unwrap();
        }
        write_atomic(
            &root.join("summary.json"),
            format!("{{\"particles\": {n}}}\n").as_bytes(),
        )
        .unwrap();
    }
}
