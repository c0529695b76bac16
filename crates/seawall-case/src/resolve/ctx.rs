//! [`Ctx`], a cursor into the located tree that follows a field path, and the checks of
//! single values that report at it.

use std::fmt::Display;

use crate::de::{join, one_of};
use crate::error::{CaseError, ErrorLocation};
use crate::settings::Place;
use crate::tree::Node;

/// A cursor into the located tree that follows a field path.
#[derive(Clone)]
pub(super) struct Ctx<'a> {
    pub(super) file: &'a str,
    pub(super) node: Option<&'a Node>,
    pub(super) at: ErrorLocation,
    pub(super) path: String,
}

impl<'a> Ctx<'a> {
    pub(super) fn root(file: &'a str, root: &'a Node) -> Self {
        Ctx {
            file,
            node: Some(root),
            at: root.at.clone(),
            path: String::new(),
        }
    }

    /// The field `key` of this mapping; where it is absent, errors point at this mapping.
    pub(super) fn key(&self, key: &str) -> Ctx<'a> {
        let child = self.node.and_then(|n| n.get(key));
        Ctx {
            file: self.file,
            node: child,
            at: child.map_or_else(|| self.at.clone(), |n| n.at.clone()),
            path: join(&self.path, key),
        }
    }

    /// The key token of `key` (for "this field is not allowed here").
    pub(super) fn key_token(&self, key: &str) -> Ctx<'a> {
        let mut c = self.key(key);
        if let Some(at) = self.node.and_then(|n| n.key_at(key)) {
            c.at = at.clone();
        }
        c
    }

    /// Element `i` of this list.
    pub(super) fn idx(&self, i: usize) -> Ctx<'a> {
        let child = self.node.and_then(|n| n.index(i));
        Ctx {
            file: self.file,
            node: child,
            at: child.map_or_else(|| self.at.clone(), |n| n.at.clone()),
            path: format!("{}[{i}]", self.path),
        }
    }

    pub(super) fn err(&self, msg: impl Into<String>) -> CaseError {
        CaseError::new(self.file, self.at.clone(), self.path.clone(), msg)
    }

    pub(super) fn place(&self) -> Place {
        Place {
            at: self.at.clone(),
            path: self.path.clone(),
        }
    }
}

pub(super) type R<T> = Result<T, CaseError>;

/// Records and returns `value`, or the default when absent.
pub(super) fn or_default<T: Clone>(
    defaults: &mut Vec<(String, String)>,
    path: &str,
    value: Option<T>,
    default: T,
    show: impl Fn(&T) -> String,
) -> T {
    match value {
        Some(v) => v,
        None => {
            defaults.push((path.to_owned(), show(&default)));
            default
        }
    }
}

pub(super) fn num(x: &f64) -> String {
    crate::display::num(*x)
}

pub(super) fn finite(c: &Ctx, x: f64) -> R<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(c.err(format!("expected a finite number, found {x}")))
    }
}

pub(super) fn positive(c: &Ctx, x: f64) -> R<f64> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(c.err(format!("expected a positive number, found {x}")))
    }
}

pub(super) fn non_negative(c: &Ctx, x: f64) -> R<f64> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(c.err(format!("expected a number >= 0, found {x}")))
    }
}

pub(super) fn in_range(c: &Ctx, x: f64, lo: f64, hi: f64, what: impl Display) -> R<f64> {
    if x.is_finite() && (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(c.err(format!("expected {what}, found {x}")))
    }
}

/// A vector of exactly `d` finite entries.
pub(super) fn vector(c: &Ctx, v: &[f64], d: usize) -> R<Vec<f64>> {
    if v.len() != d {
        return Err(c.err(format!(
            "expected {d} entries (one per axis, the case has dimension {d}), found {}",
            v.len()
        )));
    }
    for (i, x) in v.iter().enumerate() {
        finite(&c.idx(i), *x)?;
    }
    Ok(v.to_vec())
}

pub(super) fn required<'v, T>(c: &Ctx, value: &'v Option<T>, what: &str) -> R<&'v T> {
    value
        .as_ref()
        .ok_or_else(|| c.err(format!("missing required field for {what}")))
}

/// Errors for the fields present that `kind` does not take.
pub(super) fn reject_extra(
    c: &Ctx,
    what: &str,
    present: &[(&str, bool)],
    allowed: &[&str],
) -> R<()> {
    for (field, is_present) in present {
        if *is_present && !allowed.contains(field) {
            return Err(c.key_token(field).err(format!(
                "{what} does not take `{field}`; it takes {}",
                one_of(allowed).replace(" or ", " and ")
            )));
        }
    }
    Ok(())
}

/// `min` and `max` with `min < max` in every component.
pub(super) fn min_max(
    c: &Ctx,
    min: &Option<Vec<f64>>,
    max: &Option<Vec<f64>>,
    what: &str,
    d: usize,
) -> R<(Vec<f64>, Vec<f64>)> {
    let lo = vector(&c.key("min"), required(&c.key("min"), min, what)?, d)?;
    let hi = vector(&c.key("max"), required(&c.key("max"), max, what)?, d)?;
    for (a, (l, h)) in lo.iter().zip(&hi).enumerate() {
        if l >= h {
            return Err(c.key("max").idx(a).err(format!(
                "expected min < max in every component; component {a} has min {l} >= max {h}"
            )));
        }
    }
    Ok((lo, hi))
}

pub(super) fn points(c: &Ctx, pts: &[Vec<f64>], at_least: usize, d: usize) -> R<Vec<Vec<f64>>> {
    if pts.len() < at_least {
        return Err(c.err(format!(
            "expected at least {at_least} points, found {}",
            pts.len()
        )));
    }
    pts.iter()
        .enumerate()
        .map(|(i, p)| vector(&c.idx(i), p, d))
        .collect()
}

pub(super) fn pair(p: &[f64]) -> [f64; 2] {
    [
        p.first().copied().unwrap_or(0.0),
        p.get(1).copied().unwrap_or(0.0),
    ]
}

pub(super) fn triple(p: &[f64]) -> [f64; 3] {
    [
        p.first().copied().unwrap_or(0.0),
        p.get(1).copied().unwrap_or(0.0),
        p.get(2).copied().unwrap_or(0.0),
    ]
}

/// A name that can be a file stem: not empty, no path separator, no control character.
pub(super) fn file_name(c: &Ctx, n: &str) -> R<String> {
    if n.trim().is_empty() || n.contains(['/', '\\']) || n.chars().any(char::is_control) {
        return Err(c.err(format!(
            "expected a non-empty name without path separators, found \"{}\"",
            n.escape_debug()
        )));
    }
    Ok(n.to_owned())
}
