//! Safe names: identifiers built from URDF names, and URDF text made safe inside comments and LaTeX.
//!
//! URDF names may contain anything (quotes, `*/`, newlines, `<script>`, keywords). They reach generated code
//! only as (a) the sanitised prefix of identifiers and (b) quoted text inside comments, escaped so that no
//! comment of any target language can be ended or broken by it.

use std::collections::HashSet;

/// Reserved words of the target languages (C99/C++, Rust, JavaScript/TypeScript, Python, MATLAB/Octave), plus
/// names of the standard functions generated code calls. An identifier equal to one gets a trailing `_`.
#[rustfmt::skip]
const RESERVED: &[&str] = &[
    // C / C++
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
    "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
    "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while",
    "_Bool", "_Complex", "_Imaginary", "bool", "class", "delete", "new", "namespace", "template", "this",
    "throw", "try", "catch", "main", "sin", "cos", "NULL",
    // Rust
    "as", "async", "await", "crate", "dyn", "false", "fn", "impl", "in", "let", "loop", "match", "mod",
    "move", "mut", "pub", "ref", "self", "Self", "super", "trait", "true", "type", "unsafe", "use", "where",
    "abstract", "become", "box", "final", "macro", "override", "priv", "typeof", "unsized", "virtual",
    "yield", "try", "gen", "f64",
    // JavaScript / TypeScript
    "arguments", "debugger", "export", "extends", "finally", "function", "import", "instanceof", "of",
    "var", "void", "with", "implements", "interface", "package", "private", "protected", "public", "null",
    "undefined", "NaN", "Infinity", "eval", "any", "number", "string", "declare", "readonly", "Math",
    // Python
    "and", "assert", "def", "del", "elif", "except", "from", "global", "is", "lambda", "nonlocal", "not",
    "or", "pass", "raise", "None", "True", "False", "math", "np", "numpy",
    // MATLAB / Octave
    "end", "endfunction", "endif", "endfor", "endwhile", "otherwise", "parfor", "spmd", "unwind_protect",
    "unwind_protect_cleanup", "end_try_catch", "end_unwind_protect", "methods", "properties", "events",
    "classdef", "persistent", "until", "zeros", "pi", "i", "j", "ans",
];

/// Longest identifier prefix taken from a URDF name (MATLAB allows 63 characters in all).
const MAX_PREFIX: usize = 40;

pub fn is_reserved(s: &str) -> bool {
    RESERVED.contains(&s)
}

/// An identifier from arbitrary text: `[A-Za-z0-9_]` only (other characters become `_`, runs collapsed), not
/// starting with a digit or `_`, not empty, not a reserved word, at most 40 characters.
pub fn identifier(text: &str) -> String {
    let mut s = String::new();
    for ch in text.chars() {
        if ch.is_ascii_alphanumeric() {
            s.push(ch);
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    let mut s = s.trim_matches('_').to_string();
    s.truncate(MAX_PREFIX);
    let mut s = s.trim_end_matches('_').to_string();
    if s.is_empty() {
        s = "robot".into();
    }
    if s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert_str(0, "r_");
    }
    if is_reserved(&s) {
        s.push('_');
    }
    s
}

/// Makes identifiers unique by appending `_2`, `_3`, ...
#[derive(Default)]
pub struct Namer {
    used: HashSet<String>,
}

impl Namer {
    pub fn new() -> Namer {
        Namer::default()
    }

    /// Reserve a fixed name (generated names such as `q`, `tau`).
    pub fn reserve(&mut self, s: &str) {
        self.used.insert(s.to_string());
    }

    /// A unique identifier made from `text`.
    pub fn name(&mut self, text: &str) -> String {
        let base = identifier(text);
        let mut s = base.clone();
        let mut k = 2;
        while !self.used.insert(s.clone()) {
            s = format!("{base}_{k}");
            k += 1;
        }
        s
    }
}

/// The identifier prefix of a robot's functions (`<prefix>_inverse_dynamics`, `<prefix>_dynamics.h`).
pub fn prefix(robot_name: &str) -> String {
    identifier(robot_name)
}

/// Text as a double-quoted, ASCII-only string safe inside every comment syntax: `\` `"` escaped, control and
/// non-ASCII characters as `\n`, `\t` or `\u{XXXX}`, and the pairs that open or close comments (`/*`, `*/`,
/// `??` trigraphs, `%{`, `#{`) broken with a backslash. Nothing in the result can end a `/* */`, `//`, `#`
/// or `%` comment, and it never ends with a backslash.
pub fn comment_text(text: &str) -> String {
    let mut s = String::with_capacity(text.len() + 2);
    s.push('"');
    let mut prev = '\0';
    for ch in text.chars() {
        match ch {
            '\\' => s.push_str("\\\\"),
            '"' => s.push_str("\\\""),
            '\n' => s.push_str("\\n"),
            '\r' => s.push_str("\\r"),
            '\t' => s.push_str("\\t"),
            '/' if prev == '*' => s.push_str("\\/"),
            '*' if prev == '/' => s.push_str("\\*"),
            '?' if prev == '?' => s.push_str("\\?"),
            '{' if prev == '%' || prev == '#' => s.push_str("\\{"),
            '}' if prev == '%' || prev == '#' => s.push_str("\\}"),
            c if (' '..='~').contains(&c) => s.push(c),
            c => s.push_str(&format!("\\u{{{:04X}}}", c as u32)),
        }
        prev = ch;
    }
    s.push('"');
    s
}

/// Text as LaTeX text-mode material (for `\texttt{...}` or plain text): specials escaped, non-ASCII as U+XXXX.
pub fn latex_text(text: &str) -> String {
    let mut s = String::new();
    for ch in text.chars() {
        match ch {
            '\\' => s.push_str("\\textbackslash{}"),
            '{' => s.push_str("\\{"),
            '}' => s.push_str("\\}"),
            '$' | '&' | '#' | '_' | '%' => {
                s.push('\\');
                s.push(ch);
            }
            '^' => s.push_str("\\textasciicircum{}"),
            '~' => s.push_str("\\textasciitilde{}"),
            '<' => s.push_str("\\textless{}"),
            '>' => s.push_str("\\textgreater{}"),
            '|' => s.push_str("\\textbar{}"),
            '"' => s.push_str("\\textquotedbl{}"),
            '\n' | '\r' | '\t' => s.push(' '),
            c if (' '..='~').contains(&c) => s.push(c),
            c => s.push_str(&format!("U+{:04X}", c as u32)),
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_are_safe() {
        assert_eq!(identifier("puma560"), "puma560");
        assert_eq!(identifier("int"), "int_");
        assert_eq!(identifier("3dof arm"), "r_3dof_arm");
        assert_eq!(identifier("*/ <script>"), "script");
        assert_eq!(identifier(""), "robot");
        assert_eq!(identifier("\u{e9}"), "robot");
        let mut n = Namer::new();
        assert_eq!(n.name("a b"), "a_b");
        assert_eq!(n.name("a-b"), "a_b_2");
    }

    #[test]
    fn comments_cannot_be_ended() {
        let c = comment_text("*/ x /* \n ??/ %{ \u{2028} \\");
        assert!(!c.contains("*/") && !c.contains("/*") && !c.contains('\n') && !c.contains("??"));
        assert!(!c.contains("%{") && c.is_ascii() && c.ends_with('"'));
    }
}
