//! The one error type of symdyn: every failure names what is wrong and where.

use crate::rules::limits::{MAX_LISTED_NAMES, MAX_QUOTED_CHARS, MAX_UNQUOTED_CHARS};
use std::borrow::Cow;
use thiserror::Error;

/// Everything that can go wrong, from reading a URDF to exporting code.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The text is not well-formed URDF XML (the parser's message, with its position when it gives one).
    #[error("malformed URDF: {}", clip(.0))]
    Xml(String),
    /// The input is larger than symdyn accepts.
    #[error("input too large: {size} (bytes, or moving joints; limit {limit})")]
    TooLarge { size: usize, limit: usize },
    /// The XML nests deeper or holds more elements than symdyn reads (found before any parser runs).
    #[error("URDF refused: line {line}: more than {max} {what} (the {limit} limit)")]
    XmlLimit {
        /// Which limit: "nesting" or "element-count".
        limit: &'static str,
        /// What it counts: "levels of nested elements" or "elements".
        what: &'static str,
        max: usize,
        /// The line where it was passed.
        line: usize,
    },
    /// Two links or two joints share a name.
    #[error("duplicate {kind} name {}", quoted(.name))]
    DuplicateName { kind: &'static str, name: String },
    /// A joint refers to a link that is not declared.
    #[error("joint {}: {role} link {} does not exist", quoted(.joint), quoted(.link))]
    MissingLink {
        joint: String,
        role: &'static str,
        link: String,
    },
    /// The links do not form one tree.
    #[error("{}", clip(.0))]
    Topology(String),
    /// A number is NaN, infinite or out of its allowed range.
    #[error("{}: attribute {attribute} has invalid value {}", clip(.element), clip(.value))]
    BadNumber {
        element: String,
        attribute: &'static str,
        value: String,
    },
    /// A joint type symdyn does not model.
    #[error("joint {}: type {} is not supported (supported: revolute, continuous, prismatic, fixed)", quoted(.joint), clip(.kind))]
    Unsupported { joint: String, kind: String },
    /// A mimic joint is inconsistent.
    #[error("joint {}: mimic {}", quoted(.joint), clip(.reason))]
    Mimic { joint: String, reason: String },
    /// The moving subtree of a joint carries no mass, so the inertia matrix would be singular.
    #[error("joint {}: the bodies it moves (links {}) have no mass and no inertia (the inertia matrix would be singular)", quoted(.joint), clip(&format!("\"{}\"", .links)))]
    Massless { joint: String, links: String },
    /// A size budget was exceeded.
    #[error("size budget exceeded while developing {expression}: {size} addends (budget {budget}; raise it with --max-addends or the option maxAddends); the graph form stands in for it")]
    Budget {
        expression: String,
        size: usize,
        budget: usize,
    },
    /// The work bound of one development was reached (term products, 64 per addend of the budget).
    #[error("work limit reached while developing {expression}: {work} term products (limit {limit}, 64 per addend of the budget; raise it with --max-addends or the option maxAddends); the graph form stands in for it")]
    WorkLimit {
        expression: String,
        work: u64,
        limit: u64,
    },
    /// The call's deadline (`--deadline`, `deadlineMs`) passed.
    #[error("deadline of {ms} ms reached before {expression} was developed (raise it with --deadline or the option deadlineMs); the graph form stands in for it")]
    Deadline { expression: String, ms: u64 },
    /// A variable's degree would exceed what a monomial holds.
    #[error(
        "developing {expression}: a variable's degree exceeds 255; the graph form stands in for it"
    )]
    Degree { expression: String },
    /// The caller stopped the work (a progress callback returned false or threw).
    #[error("cancelled while developing {0}")]
    Cancelled(String),
    /// A link's inertia cannot belong to a rigid body (not positive semi-definite, or principal moments that
    /// break the triangle inequality).
    #[error("link {} <inertial>: the inertia is not that of a rigid body: {}", quoted(.link), clip(.reason))]
    Inertia { link: String, reason: String },
    /// A caller passed arguments of the wrong shape (its quoted user values cut as `clip` cuts them).
    #[error("{}", clip(.0))]
    Argument(String),
    /// No expression with that name.
    #[error("no expression named {}", quoted(.0))]
    UnknownExpression(String),
}

pub type Result<T> = std::result::Result<T, Error>;

/// The start of `s` up to its `n`-th character (a char boundary), or None when `s` has at most `n` characters.
fn cut(s: &str, n: usize) -> Option<&str> {
    s.char_indices().nth(n).map(|(i, _)| &s[..i])
}

/// `s` as a message shows a user value: whole when short, else its start, "…" and its length, e.g.
/// `0.1 0.2 0.3 … (1048576 characters)` (at most `max` characters of `s`, counting the "…").
pub fn shorten(s: &str, max: usize) -> Cow<'_, str> {
    match cut(s, max) {
        None => Cow::Borrowed(s),
        Some(_) => {
            let head = cut(s, max.saturating_sub(1)).unwrap_or("");
            Cow::Owned(format!("{head}… ({} characters)", s.chars().count()))
        }
    }
}

/// A user value in double quotes, cut when long: `"0.1 0.2 0.3 …" (1048576 characters)`.
pub fn quoted(s: &str) -> String {
    match cut(s, MAX_QUOTED_CHARS) {
        None => format!("\"{s}\""),
        Some(_) => {
            let head = cut(s, MAX_QUOTED_CHARS - 1).unwrap_or("");
            format!("\"{head}…\" ({} characters)", s.chars().count())
        }
    }
}

/// Names as a message lists them: each quoted (`quoted`), at most `MAX_LISTED_NAMES` of them, then how many
/// in all: `"a", "b", "c", … (40 in all)`.
pub fn quoted_list<S: AsRef<str>>(names: &[S]) -> String {
    let mut out: Vec<String> = names
        .iter()
        .take(MAX_LISTED_NAMES)
        .map(|n| quoted(n.as_ref()))
        .collect();
    if names.len() > MAX_LISTED_NAMES {
        out.push(format!("… ({} in all)", names.len()));
    }
    out.join(", ")
}

/// A message with every double-quoted part (where messages put user values) longer than `MAX_QUOTED_CHARS`
/// cut as `quoted` cuts it; an unclosed quote runs to the end. A user value with a quote of its own shifts
/// the pairing, so the parts outside quotes are cut too, past `MAX_UNQUOTED_CHARS`.
pub fn clip(text: &str) -> Cow<'_, str> {
    let parts: Vec<&str> = text.split('"').collect();
    let long = |k: usize, p: &str| {
        let max = if k.is_multiple_of(2) {
            MAX_UNQUOTED_CHARS
        } else {
            MAX_QUOTED_CHARS
        };
        cut(p, max).is_some()
    };
    if !parts.iter().enumerate().any(|(k, p)| long(k, p)) {
        return Cow::Borrowed(text);
    }
    let mut out = String::new();
    for (k, p) in parts.iter().enumerate() {
        if k % 2 == 0 {
            out.push_str(&shorten(p, MAX_UNQUOTED_CHARS));
        } else if k + 1 == parts.len() {
            // unclosed
            out.push('"');
            out.push_str(&shorten(p, MAX_QUOTED_CHARS));
        } else {
            out.push_str(&quoted(p));
        }
    }
    Cow::Owned(out)
}
