//! The YAML document as a tree of located nodes, and the `--set` overrides applied to it.
//!
//! # How overrides keep locations
//!
//! The case text is parsed once by serde-saphyr into a generic tree in which every node
//! (and every mapping key) is read through [`serde_saphyr::Spanned`], so each carries the
//! line and column it came from. An override `path.to.key=value` parses `value` as YAML on
//! its own and grafts it into the tree at `path.to.key`, replacing what was there (or adding
//! the key); every node of the graft is stamped [`ErrorLocation::Override`] with the
//! override's text. Nothing is re-parsed and no text is patched, so all the nodes the
//! overrides did not touch keep their original line and column. The typed case is then
//! deserialized from the tree (see `de.rs`) and validated with the same node locations, so
//! an error in an overridden value names the override, and any other error names its line.

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_saphyr::{MessageFormatter, Spanned};
use std::fmt;

use crate::error::{CaseError, ErrorLocation};

/// The field name used for errors of the YAML syntax itself.
pub(crate) const SYNTAX_FIELD: &str = "yaml";

/// A YAML node with the place it came from.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Node {
    /// The value.
    pub value: Value,
    /// Where it came from.
    pub at: ErrorLocation,
}

/// A mapping key with the place it came from.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Key {
    /// The key, as text.
    pub name: String,
    /// Where it came from.
    pub at: ErrorLocation,
}

/// The value of a [`Node`].
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Value {
    /// `~`, `null` or nothing.
    Null,
    /// `true` / `false`.
    Bool(bool),
    /// A negative integer.
    Int(i64),
    /// A non-negative integer.
    UInt(u64),
    /// A floating-point number (finite: serde-saphyr rejects untagged `.inf` and `.nan`).
    Float(f64),
    /// A string.
    Str(String),
    /// A sequence.
    Seq(Vec<Node>),
    /// A mapping, in document order (serde-saphyr rejects duplicate keys).
    Map(Vec<(Key, Node)>),
}

impl Value {
    /// A short description for error messages ("a mapping", "the number 3").
    pub fn describe(&self) -> String {
        match self {
            Value::Null => "nothing (null)".into(),
            Value::Bool(b) => format!("the boolean `{b}`"),
            Value::Int(i) => format!("the number `{i}`"),
            Value::UInt(u) => format!("the number `{u}`"),
            Value::Float(x) => format!("the number `{x:?}`"),
            Value::Str(s) => format!("the string \"{}\"", s.escape_debug()),
            Value::Seq(_) => "a sequence".into(),
            Value::Map(_) => "a mapping".into(),
        }
    }
}

impl Node {
    /// The value of `key` if this is a mapping that holds it.
    pub fn get(&self, key: &str) -> Option<&Node> {
        match &self.value {
            Value::Map(entries) => entries.iter().find(|(k, _)| k.name == key).map(|(_, v)| v),
            _ => None,
        }
    }

    /// The location of the key `key` if this is a mapping that holds it.
    pub fn key_at(&self, key: &str) -> Option<&ErrorLocation> {
        match &self.value {
            Value::Map(entries) => entries
                .iter()
                .find(|(k, _)| k.name == key)
                .map(|(k, _)| &k.at),
            _ => None,
        }
    }

    /// Element `i` if this is a sequence that long.
    pub fn index(&self, i: usize) -> Option<&Node> {
        match &self.value {
            Value::Seq(items) => items.get(i),
            _ => None,
        }
    }

    /// Stamps this node and everything under it with `at`.
    fn relocate(&mut self, at: &ErrorLocation) {
        self.at = at.clone();
        match &mut self.value {
            Value::Seq(items) => items.iter_mut().for_each(|n| n.relocate(at)),
            Value::Map(entries) => entries.iter_mut().for_each(|(k, v)| {
                k.at = at.clone();
                v.relocate(at);
            }),
            _ => {}
        }
    }
}

/// What serde-saphyr hands us: any YAML value, children with their spans.
enum Raw {
    Null,
    Bool(bool),
    Int(i64),
    UInt(u64),
    Float(f64),
    Str(String),
    Seq(Vec<Spanned<Raw>>),
    Map(Vec<(Spanned<Raw>, Spanned<Raw>)>),
}

impl<'de> Deserialize<'de> for Raw {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct RawVisitor;
        impl<'de> Visitor<'de> for RawVisitor {
            type Value = Raw;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a YAML value")
            }
            fn visit_unit<E>(self) -> Result<Raw, E> {
                Ok(Raw::Null)
            }
            fn visit_none<E>(self) -> Result<Raw, E> {
                Ok(Raw::Null)
            }
            fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Raw, D::Error> {
                Raw::deserialize(d)
            }
            fn visit_bool<E>(self, v: bool) -> Result<Raw, E> {
                Ok(Raw::Bool(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Raw, E> {
                Ok(if v >= 0 {
                    Raw::UInt(v as u64)
                } else {
                    Raw::Int(v)
                })
            }
            fn visit_u64<E>(self, v: u64) -> Result<Raw, E> {
                Ok(Raw::UInt(v))
            }
            fn visit_i128<E>(self, v: i128) -> Result<Raw, E> {
                Ok(match (i64::try_from(v), u64::try_from(v)) {
                    (_, Ok(u)) => Raw::UInt(u),
                    (Ok(i), _) => Raw::Int(i),
                    _ => Raw::Float(v as f64),
                })
            }
            fn visit_u128<E>(self, v: u128) -> Result<Raw, E> {
                Ok(u64::try_from(v).map_or(Raw::Float(v as f64), Raw::UInt))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Raw, E> {
                Ok(Raw::Float(v))
            }
            fn visit_str<E>(self, v: &str) -> Result<Raw, E> {
                Ok(Raw::Str(v.to_owned()))
            }
            fn visit_string<E>(self, v: String) -> Result<Raw, E> {
                Ok(Raw::Str(v))
            }
            fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<Raw, E> {
                Ok(Raw::Str(String::from_utf8_lossy(v).into_owned()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Raw, A::Error> {
                let mut items = Vec::new();
                while let Some(item) = seq.next_element()? {
                    items.push(item);
                }
                Ok(Raw::Seq(items))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Raw, A::Error> {
                let mut entries = Vec::new();
                while let Some(entry) = map.next_entry()? {
                    entries.push(entry);
                }
                Ok(Raw::Map(entries))
            }
        }
        deserializer.deserialize_any(RawVisitor)
    }
}

fn text_location(loc: &serde_saphyr::Location) -> ErrorLocation {
    if loc.line() == 0 {
        ErrorLocation::File
    } else {
        ErrorLocation::Text {
            line: loc.line(),
            column: loc.column(),
        }
    }
}

/// Converts serde-saphyr's tree into ours; keys must be scalars.
fn convert(raw: Spanned<Raw>, file: &str) -> Result<Node, CaseError> {
    let at = text_location(&raw.referenced);
    let value = match raw.value {
        Raw::Null => Value::Null,
        Raw::Bool(b) => Value::Bool(b),
        Raw::Int(i) => Value::Int(i),
        Raw::UInt(u) => Value::UInt(u),
        Raw::Float(x) => Value::Float(x),
        Raw::Str(s) => Value::Str(s),
        Raw::Seq(items) => Value::Seq(
            items
                .into_iter()
                .map(|n| convert(n, file))
                .collect::<Result<_, _>>()?,
        ),
        Raw::Map(entries) => {
            let mut out = Vec::with_capacity(entries.len());
            for (k, v) in entries {
                let key_at = text_location(&k.referenced);
                let name = match k.value {
                    Raw::Str(s) => s,
                    Raw::Bool(b) => b.to_string(),
                    Raw::Int(i) => i.to_string(),
                    Raw::UInt(u) => u.to_string(),
                    Raw::Float(x) => x.to_string(),
                    Raw::Null => "null".into(),
                    Raw::Seq(_) | Raw::Map(_) => {
                        return Err(CaseError::new(
                            file,
                            key_at,
                            SYNTAX_FIELD,
                            "expected a plain key name, found a sequence or mapping used as a key",
                        ));
                    }
                };
                out.push((Key { name, at: key_at }, convert(v, file)?));
            }
            Value::Map(out)
        }
    };
    Ok(Node { value, at })
}

/// serde-saphyr's message without its location suffix and developer hints.
fn syntax_message(err: &serde_saphyr::Error) -> String {
    let msg = serde_saphyr::DefaultMessageFormatter.format_message(err.without_snippet());
    let msg = msg
        .split(", set DuplicateKeyPolicy")
        .next()
        .unwrap_or_default();
    let msg = msg
        .split("; use from_str_multiple")
        .next()
        .unwrap_or_default();
    // The text may quote user input; keep it on one line.
    msg.chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect()
}

/// Parses YAML text into a located tree. Errors carry serde-saphyr's line and column.
pub(crate) fn parse_yaml(text: &str, file: &str) -> Result<Node, CaseError> {
    match serde_saphyr::from_str::<Spanned<Raw>>(text) {
        Ok(raw) => convert(raw, file),
        Err(err) => {
            let location = err
                .location()
                .map_or(ErrorLocation::File, |l| text_location(&l));
            Err(CaseError::new(
                file,
                location,
                SYNTAX_FIELD,
                syntax_message(&err),
            ))
        }
    }
}

/// One step of an override path.
#[derive(Clone, Debug, PartialEq)]
enum Seg {
    Key(String),
    Index(usize),
}

/// Renders a path prefix as the dotted field name used in messages.
fn render(segs: &[Seg]) -> String {
    let mut out = String::new();
    for s in segs {
        match s {
            Seg::Key(k) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(k);
            }
            Seg::Index(i) => out.push_str(&format!("[{i}]")),
        }
    }
    out
}

/// Parses `fluid_regions[0].velocity` into segments.
fn parse_path(path: &str) -> Result<Vec<Seg>, String> {
    let mut segs = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!(
                "expected a key path such as `resolution.dp` or `fluid_regions[0].velocity`, \
                 found `{path}`"
            ));
        }
        segs.push(Seg::Key(name.to_owned()));
        while !rest.is_empty() {
            let close = rest
                .find(']')
                .ok_or_else(|| format!("unclosed `[` in `{path}`"))?;
            let index = rest[1..close]
                .trim()
                .parse::<usize>()
                .map_err(|_| format!("expected a list index such as `[0]` in `{path}`"))?;
            segs.push(Seg::Index(index));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(format!("expected `.` or `[` after `]` in `{path}`"));
            }
        }
    }
    Ok(segs)
}

/// Applies one override `path=value` to the tree.
///
/// A key that does not exist is added (so that a default can be overridden); if it is not a
/// field of the schema, deserialization reports it as an unknown field at the override.
/// A list index may name an existing element or the next one (to append). A `null` value
/// at a list index removes that entry (`fluid_regions[1]=null`).
pub(crate) fn apply_override(root: &mut Node, text: &str, file: &str) -> Result<(), CaseError> {
    let at = ErrorLocation::Override(text.to_owned());
    let err = |field: String, msg: String| CaseError::new(file, at.clone(), field, msg);
    let Some((path, value)) = text.split_once('=') else {
        return Err(err(
            String::new(),
            "expected KEY=VALUE, such as `resolution.dp=0.002`".into(),
        ));
    };
    let path = path.trim();
    let segs = parse_path(path).map_err(|m| err(path.to_owned(), m))?;
    let mut value = parse_yaml(value, file).map_err(|e| {
        err(
            render(&segs),
            format!("the value is not valid YAML: {}", e.message),
        )
    })?;
    value.relocate(&at);

    let mut cur = root;
    for (i, seg) in segs.iter().enumerate() {
        let last = i + 1 == segs.len();
        let here = render(&segs[..=i]);
        // A missing or empty container becomes the kind this segment needs.
        let placeholder = |next: Option<&Seg>| Node {
            value: match next {
                Some(Seg::Index(_)) => Value::Seq(Vec::new()),
                Some(Seg::Key(_)) => Value::Map(Vec::new()),
                None => Value::Null,
            },
            at: at.clone(),
        };
        let next = segs.get(i + 1);
        if matches!(cur.value, Value::Null) {
            cur.value = match seg {
                Seg::Key(_) => Value::Map(Vec::new()),
                Seg::Index(_) => Value::Seq(Vec::new()),
            };
        }
        let parent = render(&segs[..i]);
        if let (true, Seg::Index(index), Value::Seq(items), Value::Null) =
            (last, seg, &mut cur.value, &value.value)
        {
            if *index >= items.len() {
                return Err(err(
                    here,
                    format!(
                        "index {index} is out of range: the list has {} entries to remove from",
                        items.len()
                    ),
                ));
            }
            items.remove(*index);
            return Ok(());
        }
        let slot: &mut Node = match (seg, &mut cur.value) {
            (Seg::Key(name), Value::Map(entries)) => {
                let pos = match entries.iter().position(|(k, _)| &k.name == name) {
                    Some(pos) => pos,
                    None => {
                        entries.push((
                            Key {
                                name: name.clone(),
                                at: at.clone(),
                            },
                            placeholder(next),
                        ));
                        entries.len() - 1
                    }
                };
                &mut entries[pos].1
            }
            (Seg::Index(index), Value::Seq(items)) => {
                if *index > items.len() {
                    return Err(err(
                        here,
                        format!(
                            "index {index} is out of range: the list has {} entries (use [{}] to \
                             append one)",
                            items.len(),
                            items.len()
                        ),
                    ));
                }
                if *index == items.len() {
                    items.push(placeholder(next));
                }
                &mut items[*index]
            }
            (Seg::Key(name), other) => {
                return Err(err(
                    parent,
                    format!("cannot set key `{name}` inside {}", Value::describe(other)),
                ));
            }
            (Seg::Index(index), other) => {
                return Err(err(
                    parent,
                    format!(
                        "cannot index [{index}] into {}, expected a list",
                        Value::describe(other)
                    ),
                ));
            }
        };
        if last {
            *slot = value;
            return Ok(());
        }
        cur = slot;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_of_nodes() {
        let t = parse_yaml("a: 1\nb:\n  c: [1, 2.5, x]\n", "f.yaml").unwrap();
        let c = t.get("b").unwrap().get("c").unwrap();
        assert_eq!(c.at, ErrorLocation::Text { line: 3, column: 6 });
        assert_eq!(c.index(1).unwrap().value, Value::Float(2.5));
        assert_eq!(
            t.key_at("b"),
            Some(&ErrorLocation::Text { line: 2, column: 1 })
        );
    }

    #[test]
    fn syntax_errors_have_locations() {
        let e = parse_yaml("a: [1, 2\nb: 3\n", "f.yaml").unwrap_err();
        assert!(
            matches!(e.location, ErrorLocation::Text { line: 2, .. }),
            "{e}"
        );
        let e = parse_yaml("a: 1\na: 2\n", "f.yaml").unwrap_err();
        assert_eq!(e.to_string(), "f.yaml:2:1: yaml: duplicate mapping key: a");
    }

    #[test]
    fn overrides_graft_and_keep_other_locations() {
        let mut t = parse_yaml("a: 1\nb:\n  c: [1, 2]\n", "f.yaml").unwrap();
        apply_override(&mut t, "b.c[1]=7", "f.yaml").unwrap();
        apply_override(&mut t, "b.d.e=[1, 2]", "f.yaml").unwrap();
        apply_override(&mut t, "z[0].q=x", "f.yaml").unwrap();
        let c = t.get("b").unwrap().get("c").unwrap();
        assert_eq!(
            c.index(0).unwrap().at,
            ErrorLocation::Text { line: 3, column: 7 }
        );
        assert_eq!(c.index(1).unwrap().value, Value::UInt(7));
        assert_eq!(
            c.index(1).unwrap().at,
            ErrorLocation::Override("b.c[1]=7".into())
        );
        let e = t.get("b").unwrap().get("d").unwrap().get("e").unwrap();
        assert!(matches!(e.value, Value::Seq(ref v) if v.len() == 2));
        assert_eq!(
            t.get("z")
                .unwrap()
                .index(0)
                .unwrap()
                .get("q")
                .unwrap()
                .value,
            Value::Str("x".into())
        );
        let err = apply_override(&mut t, "b.c[5]=1", "f.yaml").unwrap_err();
        assert_eq!(
            err.to_string(),
            "--set b.c[5]=1: b.c[5]: index 5 is out of range: the list has 2 entries (use [2] to \
             append one)"
        );
        assert!(apply_override(&mut t, "a.x=1", "f.yaml").is_err());
        assert!(apply_override(&mut t, "novalue", "f.yaml").is_err());
        assert!(apply_override(&mut t, "a..b=1", "f.yaml").is_err());
        assert!(apply_override(&mut t, "a[x]=1", "f.yaml").is_err());
        assert!(apply_override(&mut t, "a=[1", "f.yaml").is_err());
    }
}
