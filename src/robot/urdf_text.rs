//! Where in the URDF text: the pre-scan that refuses hostile nesting and sizes before any parser recurses,
//! and what an XML syntax error is about (a text cut short, an element left open). Called only by the URDF
//! door (`urdf.rs`, and `xml_tree.rs` for the parser's errors).

use crate::rules::error::{quoted, shorten, Error, Result};
use crate::rules::limits::{MAX_QUOTED_CHARS, MAX_XML_DEPTH, MAX_XML_ELEMENTS};

/// `text` with every XML comment blanked (same byte offsets and lines), so searches skip comments.
fn blank_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(a) = rest.find("<!--") {
        out.push_str(&rest[..a]);
        let end = rest[a..].find("-->").map_or(rest.len(), |b| a + b + 3);
        for c in rest[a..end].chars() {
            // one blank per byte, so offsets stay those of `text`
            let blank = if c == '\n' { "\n" } else { " " };
            out.push_str(&blank.repeat(c.len_utf8()));
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

fn line_of(text: &str, pos: usize) -> usize {
    text[..pos].matches('\n').count() + 1
}

/// Where tags stop nesting: `line N: </x> closes <y ...> opened at line M` (the XML parser gives no position).
/// Lines are counted as the scan goes, so a large input costs one pass.
fn nesting_error(text: &str) -> Option<String> {
    let clean = blank_comments(text);
    let mut stack: Vec<(String, usize, usize)> = Vec::new(); // (name, line, offset)
    let (mut i, mut line, mut counted) = (0, 1, 0);
    while let Some(a) = clean[i..].find('<').map(|a| a + i) {
        line += clean[counted..a].matches('\n').count();
        counted = a;
        let end = clean[a..].find('>').map(|b| a + b)?;
        let tag = &clean[a + 1..end];
        i = end + 1;
        if tag.starts_with('?') || tag.starts_with('!') || tag.ends_with('/') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            let name = shorten(name.trim(), MAX_QUOTED_CHARS);
            match stack.pop() {
                Some((open, _, _)) if open == name => {}
                Some((open, opened_line, off)) => {
                    let opened = clean[off..].split('>').next().unwrap_or("");
                    return Some(format!(
                        "line {line}: </{name}> closes {}> (<{open}> opened at line {opened_line} is never closed)",
                        shorten(opened.trim_end(), 2 * MAX_QUOTED_CHARS)
                    ));
                }
                None => return Some(format!("line {line}: </{name}> closes no open element")),
            }
        } else {
            let name = tag.split_whitespace().next().unwrap_or("");
            stack.push((shorten(name, MAX_QUOTED_CHARS).into_owned(), line, a));
        }
    }
    stack
        .last()
        .map(|(n, line, _)| format!("<{n}> opened at line {line} is never closed"))
}

/// Refuses what is not XML text at all, before any parser (whose message for every one of these is "No
/// elements found"): an empty file, and binary data (a control character other than tab and line breaks, or
/// a first character that cannot begin XML). A text decoded from bytes that are not UTF-8 has U+FFFD where
/// they were; alone (a Latin-1 letter in a comment) that is still text.
pub(super) fn check_is_text(text: &str) -> Result<()> {
    let body = text.trim_start_matches('\u{feff}');
    if body.trim().is_empty() {
        return Err(Error::Xml(if body.is_empty() {
            "the file is empty".into()
        } else {
            "the file is empty (whitespace only)".into()
        }));
    }
    if let Some((pos, c)) = body
        .char_indices()
        .find(|&(_, c)| c.is_control() && !matches!(c, '\t' | '\n' | '\r'))
    {
        return Err(Error::Xml(format!(
            "not XML: the file is binary (character U+{:04X} at line {})",
            c as u32,
            line_of(body, pos)
        )));
    }
    let first = body.trim_start().chars().next().unwrap_or('<');
    if first != '<' {
        let start = body.len() - body.trim_start().len();
        let head: String = body[start..].chars().take(12).collect();
        let what = if first == '\u{fffd}' {
            "the file is binary (it does not begin with UTF-8 text)".to_string()
        } else {
            format!(
                "the text begins with \"{}\" (line {}), XML with '<'",
                shorten(head.trim_end(), MAX_QUOTED_CHARS),
                line_of(body, start)
            )
        };
        return Err(Error::Xml(format!("not XML: {what}")));
    }
    Ok(())
}

/// A text cut short (a partial download, a truncated copy): it ends inside a tag, a comment, or with an
/// element still open. Says where it ends and what is left open.
fn ends_early(text: &str) -> Option<String> {
    let end = text.trim_end().len();
    let last = line_of(text, end);
    let clean = blank_comments(text);
    if let Some(c) = text.rfind("<!--") {
        if !text[c..].contains("-->") {
            return Some(format!(
                "the XML ends early at line {last}: inside a comment begun at line {}",
                line_of(text, c)
            ));
        }
    }
    if let Some(a) = clean[..end].rfind('<') {
        if !clean[a..end].contains('>') {
            let tag: String = clean[a..end].chars().take(MAX_QUOTED_CHARS).collect();
            let tag = tag.split_whitespace().next().unwrap_or("<");
            return Some(format!(
                "the XML ends early at line {last}: inside the tag {tag} begun at line {}",
                line_of(text, a)
            ));
        }
    }
    let open = nesting_error(text).filter(|m| m.ends_with("is never closed"))?;
    Some(format!("the XML ends early at line {last}: {open}"))
}

/// Refuses XML nested deeper than `MAX_XML_DEPTH` or holding more than `MAX_XML_ELEMENTS` elements, before any
/// parser sees it: the parsers recurse once per level and build a node per element. One pass without
/// recursion over the tags (comments, CDATA and processing instructions skipped); what it cannot read it
/// leaves to the parser to refuse.
pub(super) fn check_xml_shape(text: &str) -> Result<()> {
    let b = text.as_bytes();
    // the index just past `pat` searched from `from`, or the end
    let past = |from: usize, pat: &str| {
        text[from..]
            .find(pat)
            .map_or(b.len(), |k| from + k + pat.len())
    };
    // the index just past the `>` that ends a tag begun before `from` (skipping quoted values), and whether
    // the tag ends in `/>`; a `<` (never in a well-formed tag, not even quoted) ends it, so that every tag
    // after a malformed one is still counted
    let tag_end = |from: usize| -> (usize, bool) {
        let mut quote = 0u8;
        for (k, &c) in b[from..].iter().enumerate() {
            match c {
                b'<' => return (from + k, false),
                _ if c == quote => quote = 0,
                _ if quote != 0 => {}
                b'"' | b'\'' => quote = c,
                b'>' => return (from + k + 1, k > 0 && b[from + k - 1] == b'/'),
                _ => {}
            }
        }
        (b.len(), false)
    };
    let refuse = |at: usize, limit, what, max| {
        Err(Error::XmlLimit {
            limit,
            what,
            max,
            line: line_of(text, at),
        })
    };
    let (mut i, mut depth, mut elements) = (0, 0usize, 0usize);
    while let Some(a) = text[i..].find('<').map(|k| k + i) {
        let rest = &text[a..];
        i = if rest.starts_with("<!--") {
            past(a + 4, "-->")
        } else if rest.starts_with("<![CDATA[") {
            past(a + 9, "]]>")
        } else if rest.starts_with("<?") {
            past(a + 2, "?>")
        } else if rest.starts_with("<!") {
            tag_end(a + 2).0
        } else if rest.starts_with("</") {
            depth = depth.saturating_sub(1);
            tag_end(a + 2).0
        } else {
            let (end, empty) = tag_end(a + 1);
            elements += 1;
            if elements > MAX_XML_ELEMENTS {
                return refuse(a, "element-count", "elements", MAX_XML_ELEMENTS);
            }
            if !empty {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return refuse(a, "nesting", "levels of nested elements", MAX_XML_DEPTH);
                }
            }
            end
        };
    }
    Ok(())
}

/// The message of the XML parser's error at `line`, `column` (from 1): the text cut short says where it ends; a
/// closing tag that does not match says which element it closes and where that one was opened (`open`: the
/// elements open at the error, outermost first, each with its name attribute and line); anything else is the
/// parser's own message with its place.
pub(super) fn syntax_error(
    text: &str,
    line: usize,
    column: usize,
    message: &str,
    open: &[(&str, Option<&str>, usize)],
) -> Error {
    if let Some(m) = ends_early(text) {
        return Error::Xml(m);
    }
    // a closing tag that does not match: the parser stops inside it (at its name or its `>`)
    let row = text.lines().nth(line - 1).unwrap_or("");
    let before = row.char_indices().nth(column).map_or(row.len(), |(i, _)| i);
    let closing = row[..before].rfind("</").and_then(|k| {
        let tag = &row[k + 2..];
        let end = tag.find('>').unwrap_or(tag.len());
        let name = tag[..end].trim_end();
        let inside = k + 2 + end + 1 >= before;
        (inside && !name.is_empty() && !name.contains(|c: char| c.is_whitespace() || c == '<'))
            .then_some(name)
    });
    if let (Some(closing), Some(&(name, name_attr, opened))) = (closing, open.last()) {
        if closing != name {
            let tag = match name_attr {
                Some(n) => format!("<{} name={}>", shorten(name, MAX_QUOTED_CHARS), quoted(n)),
                None => format!("<{}>", shorten(name, MAX_QUOTED_CHARS)),
            };
            return Error::Xml(format!(
                "line {line}: </{}> closes {tag}, opened at line {opened} and never closed",
                shorten(closing, MAX_QUOTED_CHARS)
            ));
        }
    }
    // the parser's message may echo a name or a value, unquoted
    Error::Xml(format!(
        "line {line}, column {column}: {}",
        shorten(message, 4 * MAX_QUOTED_CHARS)
    ))
}
