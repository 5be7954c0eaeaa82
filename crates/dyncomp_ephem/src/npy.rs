//! Minimal reader of NumPy `.npy` files (format versions 1.0, 2.0 and 3.0).
//!
//! Format: NumPy Enhancement Proposal 1 (NEP 1, "A simple file format for NumPy arrays"):
//! the magic string `\x93NUMPY`, a major and a minor version byte, a little-endian header
//! length (u16 for version 1, u32 for versions 2 and 3), an ASCII (v3: UTF-8) Python dict
//! literal with the keys `descr`, `fortran_order` and `shape`, then the raw array data.
//!
//! Supported element types: `<f8`/`>f8` arrays (C or Fortran order; returned in C order)
//! and one-dimensional structured arrays of fixed-width byte strings (`|S<n>`) and `f8`
//! fields (the layout of the `de405` package's `constants.npy`).

use std::collections::BTreeMap;
use std::path::Path;

use crate::EphemError;

/// A parsed Python literal (the subset that appears in `.npy` headers).
#[derive(Debug, Clone, PartialEq)]
enum Lit {
    Str(String),
    Int(i64),
    Bool(bool),
    /// Tuples and lists alike.
    Seq(Vec<Lit>),
    Dict(BTreeMap<String, Lit>),
}

/// Recursive-descent parser over the header bytes.
struct LitParser<'a> {
    s: &'a [u8],
    pos: usize,
}

impl<'a> LitParser<'a> {
    fn skip_ws(&mut self) {
        while self.pos < self.s.len() && self.s[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_ws();
        self.s.get(self.pos).copied()
    }

    fn expect(&mut self, c: u8) -> Result<(), String> {
        match self.peek() {
            Some(x) if x == c => {
                self.pos += 1;
                Ok(())
            }
            other => Err(format!(
                "expected '{}' at header byte {}, found {:?}",
                c as char,
                self.pos,
                other.map(|b| b as char)
            )),
        }
    }

    fn parse(&mut self) -> Result<Lit, String> {
        match self.peek() {
            Some(b'{') => self.parse_dict(),
            Some(b'(') => self.parse_seq(b'(', b')'),
            Some(b'[') => self.parse_seq(b'[', b']'),
            Some(b'\'') | Some(b'"') => self.parse_str().map(Lit::Str),
            Some(c) if c.is_ascii_digit() || c == b'-' => self.parse_int(),
            Some(c) if c.is_ascii_alphabetic() => self.parse_word(),
            other => Err(format!(
                "unexpected {:?} at header byte {}",
                other.map(|b| b as char),
                self.pos
            )),
        }
    }

    fn parse_str(&mut self) -> Result<String, String> {
        let q = self.peek().ok_or("unterminated header")?;
        self.pos += 1;
        let start = self.pos;
        while self.pos < self.s.len() && self.s[self.pos] != q {
            if self.s[self.pos] == b'\\' {
                return Err("escape sequences in header strings are not supported".into());
            }
            self.pos += 1;
        }
        if self.pos >= self.s.len() {
            return Err("unterminated string in header".into());
        }
        let out = String::from_utf8_lossy(&self.s[start..self.pos]).into_owned();
        self.pos += 1;
        Ok(out)
    }

    fn parse_int(&mut self) -> Result<Lit, String> {
        let start = self.pos;
        if self.s[self.pos] == b'-' {
            self.pos += 1;
        }
        while self.pos < self.s.len() && self.s[self.pos].is_ascii_digit() {
            self.pos += 1;
        }
        // Python 2 era headers may write long integers as `123L`.
        let text = std::str::from_utf8(&self.s[start..self.pos]).map_err(|e| e.to_string())?;
        if self.pos < self.s.len() && self.s[self.pos] == b'L' {
            self.pos += 1;
        }
        text.parse::<i64>()
            .map(Lit::Int)
            .map_err(|e| format!("bad integer '{text}' in header: {e}"))
    }

    fn parse_word(&mut self) -> Result<Lit, String> {
        let start = self.pos;
        while self.pos < self.s.len() && self.s[self.pos].is_ascii_alphanumeric() {
            self.pos += 1;
        }
        match &self.s[start..self.pos] {
            b"True" => Ok(Lit::Bool(true)),
            b"False" => Ok(Lit::Bool(false)),
            w => Err(format!(
                "unexpected word '{}' in header",
                String::from_utf8_lossy(w)
            )),
        }
    }

    fn parse_seq(&mut self, open: u8, close: u8) -> Result<Lit, String> {
        self.expect(open)?;
        let mut items = Vec::new();
        loop {
            if self.peek() == Some(close) {
                self.pos += 1;
                return Ok(Lit::Seq(items));
            }
            items.push(self.parse()?);
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(c) if c == close => {}
                other => {
                    return Err(format!(
                        "expected ',' or '{}' in header, found {:?}",
                        close as char,
                        other.map(|b| b as char)
                    ))
                }
            }
        }
    }

    fn parse_dict(&mut self) -> Result<Lit, String> {
        self.expect(b'{')?;
        let mut map = BTreeMap::new();
        loop {
            if self.peek() == Some(b'}') {
                self.pos += 1;
                return Ok(Lit::Dict(map));
            }
            let key = self.parse_str()?;
            self.expect(b':')?;
            let value = self.parse()?;
            map.insert(key, value);
            match self.peek() {
                Some(b',') => self.pos += 1,
                Some(b'}') => {}
                other => {
                    return Err(format!(
                        "expected ',' or '}}' in header, found {:?}",
                        other.map(|b| b as char)
                    ))
                }
            }
        }
    }
}

/// Byte order of an `f8` element.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Endian {
    Little,
    Big,
}

fn f8_endian(descr: &str) -> Option<Endian> {
    match descr {
        "<f8" => Some(Endian::Little),
        ">f8" => Some(Endian::Big),
        "=f8" | "f8" | "float64" if cfg!(target_endian = "little") => Some(Endian::Little),
        _ => None,
    }
}

fn read_f8(bytes: &[u8], endian: Endian) -> f64 {
    let mut b = [0u8; 8];
    b.copy_from_slice(&bytes[..8]);
    match endian {
        Endian::Little => f64::from_le_bytes(b),
        Endian::Big => f64::from_be_bytes(b),
    }
}

/// The parsed header of a `.npy` file and the raw bytes after it.
struct Raw {
    descr: Lit,
    fortran_order: bool,
    shape: Vec<usize>,
    data: Vec<u8>,
}

fn format_err(path: &Path, reason: impl Into<String>) -> EphemError {
    EphemError::Format {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn read_raw(path: &Path) -> Result<Raw, EphemError> {
    let bytes = std::fs::read(path).map_err(|source| EphemError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_raw(path, bytes)
}

/// The parsed `.npy` header and the byte offset of the data.
struct Header {
    descr: Lit,
    fortran_order: bool,
    shape: Vec<usize>,
    data_start: usize,
}

fn parse_raw(path: &Path, bytes: Vec<u8>) -> Result<Raw, EphemError> {
    let h = parse_header(path, &bytes)?;
    let mut data = bytes;
    data.drain(..h.data_start);
    Ok(Raw {
        descr: h.descr,
        fortran_order: h.fortran_order,
        shape: h.shape,
        data,
    })
}

/// Parse the preamble and header dict from the first bytes of a `.npy` file (NEP 1).
fn parse_header(path: &Path, bytes: &[u8]) -> Result<Header, EphemError> {
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err(format_err(
            path,
            "not a NumPy .npy file (missing the \\x93NUMPY magic string)",
        ));
    }
    let major = bytes[6];
    let (header_len, header_start) = match major {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 => {
            if bytes.len() < 12 {
                return Err(format_err(path, "file truncated inside the .npy preamble"));
            }
            (
                u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
                12,
            )
        }
        v => {
            return Err(format_err(
                path,
                format!("unsupported .npy format version {v} (supported: 1, 2, 3)"),
            ))
        }
    };
    let data_start = header_start + header_len;
    if bytes.len() < data_start {
        return Err(format_err(path, "file truncated inside the .npy header"));
    }
    let mut parser = LitParser {
        s: &bytes[header_start..data_start],
        pos: 0,
    };
    let header = parser
        .parse()
        .map_err(|e| format_err(path, format!("unreadable .npy header: {e}")))?;
    let Lit::Dict(mut map) = header else {
        return Err(format_err(path, ".npy header is not a dict"));
    };
    let descr = map
        .remove("descr")
        .ok_or_else(|| format_err(path, ".npy header has no 'descr'"))?;
    let fortran_order = match map.remove("fortran_order") {
        Some(Lit::Bool(b)) => b,
        _ => {
            return Err(format_err(
                path,
                ".npy header has no boolean 'fortran_order'",
            ))
        }
    };
    let shape = match map.remove("shape") {
        Some(Lit::Seq(items)) => items
            .iter()
            .map(|x| match x {
                Lit::Int(n) if *n >= 0 => Ok(*n as usize),
                _ => Err(format_err(path, ".npy 'shape' holds a non-integer")),
            })
            .collect::<Result<Vec<_>, _>>()?,
        _ => return Err(format_err(path, ".npy header has no tuple 'shape'")),
    };
    Ok(Header {
        descr,
        fortran_order,
        shape,
        data_start,
    })
}

/// Read only the header of a `.npy` file: the first bytes up to the end of the header dict.
fn read_header(path: &Path, file: &mut std::fs::File) -> Result<Header, EphemError> {
    use std::io::Read;
    let io = |source| EphemError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut pre = Vec::with_capacity(256);
    file.by_ref().take(12).read_to_end(&mut pre).map_err(io)?;
    let total = match pre.get(6) {
        Some(1) if pre.len() >= 10 => 10 + u16::from_le_bytes([pre[8], pre[9]]) as usize,
        Some(2 | 3) if pre.len() >= 12 => {
            12 + u32::from_le_bytes([pre[8], pre[9], pre[10], pre[11]]) as usize
        }
        // Too short or unknown: let the parser name the problem.
        _ => pre.len(),
    };
    if total > pre.len() {
        file.by_ref()
            .take((total - pre.len()) as u64)
            .read_to_end(&mut pre)
            .map_err(io)?;
    }
    parse_header(path, &pre)
}

/// Shape of a float64 `.npy` array, from its header only.
pub fn read_f64_shape(path: &Path) -> Result<Vec<usize>, EphemError> {
    let mut file = std::fs::File::open(path).map_err(|source| EphemError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let h = read_header(path, &mut file)?;
    f8_descr(path, &h.descr)?;
    Ok(h.shape)
}

fn f8_descr(path: &Path, descr: &Lit) -> Result<Endian, EphemError> {
    match descr {
        Lit::Str(s) => f8_endian(s).ok_or_else(|| {
            format_err(
                path,
                format!("element type '{s}' is not float64 ('<f8' or '>f8')"),
            )
        }),
        _ => Err(format_err(
            path,
            "structured element type where a float64 array was expected",
        )),
    }
}

/// Rows `first .. first + count` (along the first axis) of a float64 `.npy` array, read by
/// seeking past the header and the earlier rows (C order; a Fortran-ordered file is read
/// whole and the rows taken from it). The result's shape is `[count, shape[1..]]`; also
/// returns the file's full shape.
pub fn read_f64_rows(
    path: &Path,
    first: usize,
    count: usize,
) -> Result<(F64Array, Vec<usize>), EphemError> {
    use std::io::{Read, Seek, SeekFrom};
    let io = |source| EphemError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut file = std::fs::File::open(path).map_err(io)?;
    let h = read_header(path, &mut file)?;
    let endian = f8_descr(path, &h.descr)?;
    let full_shape = h.shape.clone();
    let n_rows = *h
        .shape
        .first()
        .ok_or_else(|| format_err(path, "a 0-dimensional array has no rows"))?;
    if first.checked_add(count).map_or(true, |end| end > n_rows) {
        return Err(format_err(
            path,
            format!(
                "rows {first}..{} requested of {n_rows}",
                first.saturating_add(count)
            ),
        ));
    }
    let row_len: usize = h.shape[1..].iter().product();
    let mut shape = h.shape.clone();
    shape[0] = count;
    if h.fortran_order && h.shape.len() > 1 {
        let all = read_f64_array(path)?;
        let data = all.data[first * row_len..(first + count) * row_len].to_vec();
        return Ok((F64Array { shape, data }, full_shape));
    }
    let row_bytes = row_len
        .checked_mul(8)
        .ok_or_else(|| format_err(path, "array shape overflows"))?;
    let need = count * row_bytes;
    file.seek(SeekFrom::Start((h.data_start + first * row_bytes) as u64))
        .map_err(io)?;
    let mut buf = Vec::with_capacity(need);
    file.by_ref()
        .take(need as u64)
        .read_to_end(&mut buf)
        .map_err(io)?;
    if buf.len() < need {
        return Err(format_err(
            path,
            format!(
                "file truncated: shape {:?} needs {} data bytes, found fewer",
                h.shape,
                n_rows * row_bytes
            ),
        ));
    }
    let data = buf.chunks_exact(8).map(|c| read_f8(c, endian)).collect();
    Ok((F64Array { shape, data }, full_shape))
}

/// A float64 array in C (row-major) order.
#[derive(Debug, Clone)]
pub struct F64Array {
    pub shape: Vec<usize>,
    pub data: Vec<f64>,
}

/// Read a `.npy` file holding a float64 array; Fortran-ordered data is transposed to C order.
pub fn read_f64_array(path: &Path) -> Result<F64Array, EphemError> {
    let raw = read_raw(path)?;
    f64_array_from_raw(path, raw)
}

fn f64_array_from_raw(path: &Path, raw: Raw) -> Result<F64Array, EphemError> {
    let endian = match &raw.descr {
        Lit::Str(s) => f8_endian(s).ok_or_else(|| {
            format_err(
                path,
                format!("element type '{s}' is not float64 ('<f8' or '>f8')"),
            )
        })?,
        _ => {
            return Err(format_err(
                path,
                "structured element type where a float64 array was expected",
            ))
        }
    };
    let n: usize = raw.shape.iter().product();
    let need = n
        .checked_mul(8)
        .ok_or_else(|| format_err(path, "array shape overflows"))?;
    if raw.data.len() < need {
        return Err(format_err(
            path,
            format!(
                "file truncated: shape {:?} needs {} data bytes, found {}",
                raw.shape,
                need,
                raw.data.len()
            ),
        ));
    }
    let stored: Vec<f64> = raw.data[..need]
        .chunks_exact(8)
        .map(|c| read_f8(c, endian))
        .collect();
    let data = if raw.fortran_order && raw.shape.len() > 1 {
        fortran_to_c(&stored, &raw.shape)
    } else {
        stored
    };
    Ok(F64Array {
        shape: raw.shape,
        data,
    })
}

/// Reorder column-major (first index fastest) data into row-major (last index fastest).
fn fortran_to_c(stored: &[f64], shape: &[usize]) -> Vec<f64> {
    let nd = shape.len();
    // Strides of the stored (Fortran) layout.
    let mut f_stride = vec![1usize; nd];
    for k in 1..nd {
        f_stride[k] = f_stride[k - 1] * shape[k - 1];
    }
    let mut out = Vec::with_capacity(stored.len());
    let mut idx = vec![0usize; nd];
    for _ in 0..stored.len() {
        let off: usize = idx.iter().zip(&f_stride).map(|(i, s)| i * s).sum();
        out.push(stored[off]);
        // Advance the C-order multi-index (last axis fastest).
        for k in (0..nd).rev() {
            idx[k] += 1;
            if idx[k] < shape[k] {
                break;
            }
            idx[k] = 0;
        }
    }
    out
}

/// Read a one-dimensional structured `.npy` array of (byte-string name, float64 value)
/// records, e.g. `[('name', '|S6'), ('value', '<f8')]`. Names are trimmed of NUL padding.
pub fn read_named_constants(path: &Path) -> Result<Vec<(String, f64)>, EphemError> {
    let raw = read_raw(path)?;
    named_constants_from_raw(path, raw)
}

fn named_constants_from_raw(path: &Path, raw: Raw) -> Result<Vec<(String, f64)>, EphemError> {
    let Lit::Seq(fields) = &raw.descr else {
        return Err(format_err(
            path,
            "expected a structured array of (name, value) records",
        ));
    };
    // Byte offset, width of the name field; byte offset, byte order of the value field.
    let mut name_field: Option<(usize, usize)> = None;
    let mut value_field: Option<(usize, Endian)> = None;
    let mut offset = 0usize;
    for f in fields {
        let Lit::Seq(parts) = f else {
            return Err(format_err(path, "malformed structured field description"));
        };
        let ty = match parts.get(1) {
            Some(Lit::Str(t)) if parts.len() == 2 => t.as_str(),
            _ => {
                return Err(format_err(
                    path,
                    "structured field is not a (name, type) pair",
                ))
            }
        };
        if let Some(e) = f8_endian(ty) {
            if value_field.is_none() {
                value_field = Some((offset, e));
            }
            offset += 8;
        } else if let Some(w) = ty
            .strip_prefix("|S")
            .or_else(|| ty.strip_prefix("S"))
            .and_then(|w| w.parse::<usize>().ok())
        {
            if name_field.is_none() {
                name_field = Some((offset, w));
            }
            offset += w;
        } else {
            return Err(format_err(
                path,
                format!("unsupported structured field type '{ty}'"),
            ));
        }
    }
    let (Some((name_off, name_w)), Some((val_off, endian))) = (name_field, value_field) else {
        return Err(format_err(
            path,
            "structured array lacks a byte-string name field or a float64 value field",
        ));
    };
    if raw.fortran_order || raw.shape.len() != 1 {
        return Err(format_err(
            path,
            format!(
                "expected a one-dimensional record array, found shape {:?}",
                raw.shape
            ),
        ));
    }
    let item = offset;
    let n = raw.shape[0];
    if raw.data.len() < n * item {
        return Err(format_err(
            path,
            format!(
                "file truncated: {} records of {} bytes need {} data bytes, found {}",
                n,
                item,
                n * item,
                raw.data.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(n);
    for rec in raw.data[..n * item].chunks_exact(item) {
        let name_bytes = &rec[name_off..name_off + name_w];
        let end = name_bytes
            .iter()
            .position(|&b| b == 0)
            .unwrap_or(name_bytes.len());
        let name = String::from_utf8_lossy(&name_bytes[..end])
            .trim()
            .to_string();
        out.push((name, read_f8(&rec[val_off..], endian)));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn npy_bytes(header: &str, data: &[u8]) -> Vec<u8> {
        let mut h = header.to_string();
        // Pad so that the data starts on a 64-byte boundary, as NumPy does.
        let total = 10 + h.len() + 1;
        let pad = (64 - total % 64) % 64;
        h.push_str(&" ".repeat(pad));
        h.push('\n');
        let mut out = b"\x93NUMPY\x01\x00".to_vec();
        out.extend_from_slice(&(h.len() as u16).to_le_bytes());
        out.extend_from_slice(h.as_bytes());
        out.extend_from_slice(data);
        out
    }

    /// Rows read by seeking equal the rows of the whole array (C and Fortran order, little
    /// and big endian); out-of-range rows and truncated files are errors.
    #[test]
    fn rows_by_seek_equal_rows_of_the_whole_array() {
        let shape = [5usize, 3, 2];
        let val = |i: usize, j: usize, k: usize| (100 * i + 10 * j + k) as f64 + 0.25;
        let (mut c_le, mut c_be, mut f_le) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..5 {
            for j in 0..3 {
                for k in 0..2 {
                    c_le.extend_from_slice(&val(i, j, k).to_le_bytes());
                    c_be.extend_from_slice(&val(i, j, k).to_be_bytes());
                }
            }
        }
        for k in 0..2 {
            for j in 0..3 {
                for i in 0..5 {
                    f_le.extend_from_slice(&val(i, j, k).to_le_bytes());
                }
            }
        }
        let dir = std::env::temp_dir().join(format!("dyncomp_npy_rows_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let files = [
            (
                "c_le",
                "{'descr': '<f8', 'fortran_order': False, 'shape': (5, 3, 2), }",
                c_le,
            ),
            (
                "c_be",
                "{'descr': '>f8', 'fortran_order': False, 'shape': (5, 3, 2), }",
                c_be,
            ),
            (
                "f_le",
                "{'descr': '<f8', 'fortran_order': True, 'shape': (5, 3, 2), }",
                f_le,
            ),
        ];
        let mut checked = 0;
        for (name, header, data) in &files {
            let path = dir.join(format!("{name}.npy"));
            std::fs::write(&path, npy_bytes(header, data)).unwrap();
            assert_eq!(read_f64_shape(&path).unwrap(), shape.to_vec());
            let whole = read_f64_array(&path).unwrap();
            for first in 0..5 {
                for count in 1..=(5 - first) {
                    let (rows, full) = read_f64_rows(&path, first, count).unwrap();
                    assert_eq!(full, shape.to_vec());
                    assert_eq!(rows.shape, vec![count, 3, 2]);
                    assert_eq!(rows.data[..], whole.data[first * 6..(first + count) * 6]);
                    assert_eq!(rows.data[0], val(first, 0, 0), "{name}");
                    checked += 1;
                }
            }
            let err = read_f64_rows(&path, 3, 3).unwrap_err().to_string();
            assert!(err.contains("rows 3..6 requested of 5"), "{err}");
        }
        // Truncated: the header promises 5 rows, the data holds 4.
        let path = dir.join("short.npy");
        let short = &files[0].2[..4 * 6 * 8];
        std::fs::write(&path, npy_bytes(files[0].1, short)).unwrap();
        assert!(read_f64_rows(&path, 0, 4).is_ok());
        let err = read_f64_rows(&path, 4, 1).unwrap_err().to_string();
        println!("{checked} row ranges equal; truncated file: {err}");
        assert!(err.contains("truncated"), "{err}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn c_and_fortran_order_give_the_same_c_array() {
        // A 2x3x2 array a[i][j][k] = 100 i + 10 j + k, written once in each order.
        let shape = [2usize, 3, 2];
        let val = |i: usize, j: usize, k: usize| (100 * i + 10 * j + k) as f64;
        let mut c_bytes = Vec::new();
        for i in 0..2 {
            for j in 0..3 {
                for k in 0..2 {
                    c_bytes.extend_from_slice(&val(i, j, k).to_le_bytes());
                }
            }
        }
        let mut f_bytes = Vec::new();
        for k in 0..2 {
            for j in 0..3 {
                for i in 0..2 {
                    f_bytes.extend_from_slice(&val(i, j, k).to_le_bytes());
                }
            }
        }
        let p = Path::new("test.npy");
        let c = parse_raw(
            p,
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3, 2), }",
                &c_bytes,
            ),
        )
        .and_then(|r| f64_array_from_raw(p, r))
        .unwrap();
        let f = parse_raw(
            p,
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': True, 'shape': (2, 3, 2), }",
                &f_bytes,
            ),
        )
        .and_then(|r| f64_array_from_raw(p, r))
        .unwrap();
        assert_eq!(c.shape, shape);
        assert_eq!(f.shape, shape);
        let mut max_diff = 0.0f64;
        for i in 0..2 {
            for j in 0..3 {
                for k in 0..2 {
                    let n = (i * 3 + j) * 2 + k;
                    max_diff = max_diff.max((c.data[n] - val(i, j, k)).abs());
                    max_diff = max_diff.max((f.data[n] - val(i, j, k)).abs());
                }
            }
        }
        println!("npy C/Fortran order: max |element - expected| = {max_diff:e}");
        assert_eq!(max_diff, 0.0);
    }

    #[test]
    fn big_endian_and_structured_records() {
        let p = Path::new("const.npy");
        let mut rec = Vec::new();
        for (name, v) in [("EMRAT", 81.30056f64), ("AU", 149597870.691)] {
            let mut nb = [0u8; 6];
            nb[..name.len()].copy_from_slice(name.as_bytes());
            rec.extend_from_slice(&nb);
            rec.extend_from_slice(&v.to_le_bytes());
        }
        let got = parse_raw(
            p,
            npy_bytes(
                "{'descr': [('name', '|S6'), ('value', '<f8')], 'fortran_order': False, 'shape': (2,), }",
                &rec,
            ),
        )
        .and_then(|r| named_constants_from_raw(p, r))
        .unwrap();
        println!("structured records: {got:?}");
        assert_eq!(
            got,
            vec![
                ("EMRAT".to_string(), 81.30056),
                ("AU".to_string(), 149597870.691)
            ]
        );

        let be = parse_raw(
            p,
            npy_bytes(
                "{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }",
                &1.25f64.to_be_bytes(),
            ),
        )
        .and_then(|r| f64_array_from_raw(p, r))
        .unwrap();
        println!("big-endian element: {}", be.data[0]);
        assert_eq!(be.data, vec![1.25]);
    }

    #[test]
    fn garbled_files_are_rejected_with_the_reason() {
        let p = Path::new("bad.npy");
        let e = parse_raw(p, b"PK\x03\x04 not npy at all".to_vec())
            .err()
            .unwrap()
            .to_string();
        println!("{e}");
        assert!(e.contains("bad.npy") && e.contains("magic"));

        let e = parse_raw(
            p,
            npy_bytes(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }",
                &[0u8; 16],
            ),
        )
        .and_then(|r| f64_array_from_raw(p, r))
        .err()
        .unwrap()
        .to_string();
        println!("{e}");
        assert!(e.contains("bad.npy") && e.contains("truncated"));

        let e = parse_raw(
            p,
            npy_bytes(
                "{'descr': '<i4', 'fortran_order': False, 'shape': (1,), }",
                &[0u8; 4],
            ),
        )
        .and_then(|r| f64_array_from_raw(p, r))
        .err()
        .unwrap()
        .to_string();
        println!("{e}");
        assert!(e.contains("'<i4'"));

        let e = parse_raw(p, npy_bytes("{'descr': '<f8', 'fortran_order': False", &[]))
            .err()
            .unwrap()
            .to_string();
        println!("{e}");
        assert!(e.contains("header"));
    }
}
