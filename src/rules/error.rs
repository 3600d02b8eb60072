//! The one error type of symdyn: every failure names what is wrong and where.

use thiserror::Error;

/// Everything that can go wrong, from reading a URDF to exporting code.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// The text is not well-formed URDF XML (the parser's message, with its position when it gives one).
    #[error("malformed URDF: {0}")]
    Xml(String),
    /// The input is larger than symdyn accepts.
    #[error("input too large: {size} (bytes, or moving joints; limit {limit})")]
    TooLarge { size: usize, limit: usize },
    /// Two links or two joints share a name.
    #[error("duplicate {kind} name \"{name}\"")]
    DuplicateName { kind: &'static str, name: String },
    /// A joint refers to a link that is not declared.
    #[error("joint \"{joint}\": {role} link \"{link}\" does not exist")]
    MissingLink {
        joint: String,
        role: &'static str,
        link: String,
    },
    /// The links do not form one tree.
    #[error("{0}")]
    Topology(String),
    /// A number is NaN, infinite or out of its allowed range.
    #[error("{element}: attribute {attribute} has invalid value {value}")]
    BadNumber {
        element: String,
        attribute: &'static str,
        value: String,
    },
    /// A joint type symdyn does not model.
    #[error("joint \"{joint}\": type {kind} is not supported (supported: revolute, continuous, prismatic, fixed)")]
    Unsupported { joint: String, kind: String },
    /// A mimic joint is inconsistent.
    #[error("joint \"{joint}\": mimic {reason}")]
    Mimic { joint: String, reason: String },
    /// The moving subtree of a joint carries no mass, so the inertia matrix would be singular.
    #[error("joint \"{joint}\": the bodies it moves (links \"{links}\") have no mass and no inertia (the inertia matrix would be singular)")]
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
    #[error("link \"{link}\" <inertial>: the inertia is not that of a rigid body: {reason}")]
    Inertia { link: String, reason: String },
    /// A caller passed arguments of the wrong shape.
    #[error("{0}")]
    Argument(String),
    /// No expression with that name.
    #[error("no expression named \"{0}\"")]
    UnknownExpression(String),
}

pub type Result<T> = std::result::Result<T, Error>;
