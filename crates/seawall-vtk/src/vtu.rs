//! The `.vtu` frame written as it is encoded: each data array goes to the file through a
//! base64 encoder in small pieces, so a frame costs no memory beyond its arrays. (`vtkio`
//! builds the whole document as one string first, whose growth by doubling made a frame of
//! 4·10^5 3D particles peak at 266 MB, three quarters of the run's memory.) The document
//! is the one `vtkio` writes (see the crate docs), so `vtkio` and ParaView read it alike.

use std::io::{self, Write};

use base64::engine::general_purpose::STANDARD;
use base64::write::EncoderWriter;

use crate::{ArrayData, PointArray, xml_attr_escape};

/// Bytes handed to the encoder at a time.
const PIECE: usize = 8192;

/// Write the `.vtu` document of `points` (3-vectors, one `VTK_VERTEX` cell each) and
/// `arrays`, already checked to hold one tuple per point under unique names.
pub(crate) fn write(
    w: &mut impl Write,
    points: &ArrayData,
    arrays: &[PointArray],
) -> io::Result<()> {
    let n = points.len();
    write!(
        w,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" \
         byte_order=\"LittleEndian\" header_type=\"UInt64\"><UnstructuredGrid>\
         <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\"><PointData"
    )?;
    // The first scalar and the first vector array are the active ones, as vtkio marks them.
    let first = |vector: bool| {
        arrays
            .iter()
            .find(|a| a.data.is_vectors() == vector)
            .map(|a| xml_attr_escape(a.name))
    };
    if let Some(name) = first(false) {
        write!(w, " Scalars=\"{name}\"")?;
    }
    if let Some(name) = first(true) {
        write!(w, " Vectors=\"{name}\"")?;
    }
    w.write_all(b">")?;
    for a in arrays {
        values(w, &xml_attr_escape(a.name), &a.data)?;
    }
    w.write_all(b"</PointData><Points>")?;
    values(w, "Points", points)?;
    w.write_all(b"</Points><Cells>")?;
    let index = |i: usize, first: u64| (i as u64 + first).to_le_bytes();
    data_array(w, "UInt64", "connectivity", 1, (0..n).map(|i| index(i, 0)))?;
    data_array(w, "UInt64", "offsets", 1, (0..n).map(|i| index(i, 1)))?;
    // VTK_VERTEX = 1.
    data_array(w, "UInt8", "types", 1, (0..n).map(|_| [1u8]))?;
    w.write_all(b"</Cells></Piece></UnstructuredGrid></VTKFile>\n")
}

/// The data array `name` of `data`.
fn values(w: &mut impl Write, name: &str, data: &ArrayData) -> io::Result<()> {
    let vector = |v: [f64; 3]| -> [u8; 24] {
        let mut b = [0; 24];
        for (b, x) in b.chunks_exact_mut(8).zip(v) {
            b.copy_from_slice(&x.to_le_bytes());
        }
        b
    };
    match data {
        ArrayData::Scalars(v) => {
            data_array(w, "Float64", name, 1, v.iter().map(|x| x.to_le_bytes()))
        }
        ArrayData::Vectors3(v) => data_array(w, "Float64", name, 3, v.iter().map(|&v| vector(v))),
        ArrayData::Ints(v) => data_array(w, "Int64", name, 1, v.iter().map(|x| x.to_le_bytes())),
        ArrayData::ScalarsOf(n, f) => {
            data_array(w, "Float64", name, 1, (0..*n).map(|i| f(i).to_le_bytes()))
        }
        ArrayData::Vectors3Of(n, f) => {
            data_array(w, "Float64", name, 3, (0..*n).map(|i| vector(f(i))))
        }
    }
}

/// One inline `binary` data array: base64 of the byte count (`UInt64`, little-endian)
/// followed by the values' little-endian bytes.
fn data_array<const B: usize>(
    w: &mut impl Write,
    ty: &str,
    name: &str,
    components: usize,
    values: impl ExactSizeIterator<Item = [u8; B]>,
) -> io::Result<()> {
    write!(w, "<DataArray type=\"{ty}\" Name=\"{name}\"")?;
    if components != 1 {
        write!(w, " NumberOfComponents=\"{components}\"")?;
    }
    w.write_all(b" format=\"binary\">")?;
    let mut enc = EncoderWriter::new(&mut *w, &STANDARD);
    enc.write_all(&((values.len() * B) as u64).to_le_bytes())?;
    let mut piece = Vec::with_capacity(PIECE);
    for v in values {
        piece.extend_from_slice(&v);
        if piece.len() + B > PIECE {
            enc.write_all(&piece)?;
            piece.clear();
        }
    }
    enc.write_all(&piece)?;
    enc.finish()?;
    drop(enc);
    w.write_all(b"</DataArray>")
}
