//! Where in the URDF text: the pre-scan that refuses hostile nesting and sizes before any parser recurses,
//! and the line, element and attribute an XML or urdf-rs error is about (their own messages do not say).
//! Called only by `urdf.rs`.

use crate::rules::error::{shorten, Error, Result};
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

/// The `<joint name="..">` or `<link name="..">` element enclosing byte `pos`, as `joint "name"`.
fn enclosing(text: &str, pos: usize) -> Option<Element> {
    let before = &text[..pos];
    let (kind, open) = ["joint", "link"]
        .into_iter()
        .filter_map(|k| before.rfind(&format!("<{k} ")).map(|i| (k, i)))
        .max_by_key(|x| x.1)?;
    if before[open..].contains(&format!("</{kind}>")) {
        return None;
    }
    let tag = &before[open..];
    let a = tag.find("name=\"")? + 6;
    let b = tag[a..].find('"')?;
    Some((kind, tag[a..a + b].to_string()))
}

/// Attributes that hold one number.
const NUMBER_ATTRS: &[&str] = &[
    "value",
    "ixx",
    "ixy",
    "ixz",
    "iyy",
    "iyz",
    "izz",
    "radius",
    "length",
    "multiplier",
    "offset",
    "lower",
    "upper",
    "effort",
    "velocity",
    "damping",
    "friction",
];

/// The first single-number attribute (outside comments) that does not read as a number, with its place.
fn bad_number_attribute(text: &str) -> Option<String> {
    let clean = blank_comments(text);
    let mut i = 0;
    while let Some(eq) = clean[i..].find("=\"").map(|e| e + i) {
        let start = clean[..eq]
            .rfind(|c: char| c.is_ascii_whitespace() || c == '<')
            .map_or(0, |k| k + 1);
        let name = &clean[start..eq];
        let vstart = eq + 2;
        let vend = clean[vstart..].find('"').map(|e| e + vstart)?;
        let value = &clean[vstart..vend];
        if NUMBER_ATTRS.contains(&name) && value.trim().parse::<f64>().is_err() {
            let tag_start = clean[..eq].rfind('<').map_or(0, |k| k + 1);
            let tag = clean[tag_start..].split_whitespace().next().unwrap_or("");
            let tag = shorten(tag, MAX_QUOTED_CHARS);
            let place = match enclosing(&clean, eq) {
                Some((k, n)) => format!("{k} \"{n}\" <{tag}>"),
                None => format!("<{tag}>"),
            };
            return Some(format!(
                "line {}: {place}: attribute {name}: \"{value}\" is not a number",
                line_of(&clean, eq)
            ));
        }
        i = vend + 1;
    }
    None
}

/// An element of the URDF: ("joint" or "link", its name).
type Element = (&'static str, String);

/// The first place outside comments where `needle` occurs: (line, enclosing element, byte offset).
fn locate(text: &str, needle: &str) -> Option<(usize, Option<Element>, usize)> {
    let clean = blank_comments(text);
    let pos = clean.find(needle)?;
    Some((line_of(&clean, pos), enclosing(&clean, pos), pos))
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

/// urdf-rs's messages do not say where; say which line, element and attribute failed where we can.
pub(super) fn xml_error(e: urdf_rs::UrdfError, text: &str) -> Error {
    let msg = e.to_string();
    if let Some(m) = ends_early(text) {
        return Error::Xml(m);
    }
    if msg.contains("Wrong vector element count") {
        if let (Some(a), Some(b)) = (msg.find('['), msg.rfind(']')) {
            let bad = &msg[a + 1..b];
            if let Some((line, el, pos)) = locate(text, &format!("=\"{bad}\"")) {
                let clean = blank_comments(text);
                let head = &clean[..pos];
                let attr_start = head
                    .rfind(|c: char| c.is_ascii_whitespace())
                    .map_or(0, |i| i + 1);
                let attr = &head[attr_start..];
                let tag_start = head.rfind('<').map_or(0, |i| i + 1);
                let tag = head[tag_start..].split_whitespace().next().unwrap_or("");
                let (tag, attr) = (
                    shorten(tag, MAX_QUOTED_CHARS),
                    shorten(attr, MAX_QUOTED_CHARS),
                );
                let place = match el {
                    Some((k, n)) => format!("{k} \"{n}\" <{tag}>"),
                    None => format!("<{tag}>"),
                };
                return Error::Xml(format!(
                    "line {line}: {place}: attribute {attr}: cannot read three numbers from \"{bad}\""
                ));
            }
        }
    }
    if let Some(a) = msg.find("unknown variant `") {
        let v = &msg[a + 17..];
        let v = &v[..v.find('`').unwrap_or(v.len())];
        if let Some((line, Some(("joint", joint)), _)) = locate(text, &format!("type=\"{v}\"")) {
            return Error::Unsupported {
                joint,
                kind: format!("\"{v}\" (unknown joint type, line {line})"),
            };
        }
    }
    if msg.contains("invalid float literal") || msg.contains("invalid digit") {
        if let Some(m) = bad_number_attribute(text) {
            return Error::Xml(m);
        }
    }
    if msg.contains("not properly nested") {
        if let Some(m) = nesting_error(text) {
            return Error::Xml(format!("{msg}: {m}"));
        }
    }
    // the parser's message may echo a whole value, unquoted
    Error::Xml(shorten(&msg, 4 * MAX_QUOTED_CHARS).into_owned())
}
