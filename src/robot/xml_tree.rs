//! The URDF's XML as a tree, read in one pass of xml-rs: every element with its qualified name (`prefix:name`),
//! its attributes and the line of its start tag, so that what reads it can say where a value is. Text, comments
//! and processing instructions are dropped. Called only by the URDF door (`urdf.rs`), after the pre-scan of
//! `urdf_text.rs` has bounded the nesting and the element count.

use super::urdf_text::syntax_error;
use crate::rules::error::{Error, Result};
use xml::common::Position;
use xml::reader::{EventReader, ParserConfig, XmlEvent};

/// One element: its name with its prefix, its attributes in document order, its child elements.
#[derive(Debug, Default)]
pub(super) struct El {
    pub(super) name: String,
    pub(super) attrs: Vec<(String, String)>,
    pub(super) children: Vec<El>,
    /// The line (from 1) of its start tag.
    pub(super) line: usize,
}

impl El {
    pub(super) fn attr(&self, a: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == a)
            .map(|(_, v)| v.as_str())
    }

    /// The first child named `n`.
    pub(super) fn child(&self, n: &str) -> Option<&El> {
        self.children.iter().find(|c| c.name == n)
    }

    /// Every child named `n`, in document order.
    pub(super) fn children_named<'a>(&'a self, n: &'a str) -> impl Iterator<Item = &'a El> + 'a {
        self.children.iter().filter(move |c| c.name == n)
    }
}

fn qualified(n: xml::name::OwnedName) -> String {
    match n.prefix {
        Some(p) => format!("{p}:{}", n.local_name),
        None => n.local_name,
    }
}

/// The root element of `text`. A syntax error says its line and, for a closing tag that does not match, which
/// element is left open (`urdf_text::syntax_error`).
pub(super) fn parse(text: &str) -> Result<El> {
    let config = ParserConfig::new()
        .ignore_comments(true)
        .allow_multiple_root_elements(false);
    let mut reader = EventReader::new_with_config(text.as_bytes(), config);
    // the open elements, the document itself at the bottom
    let mut stack: Vec<El> = vec![El::default()];
    loop {
        let event = reader.next();
        match event {
            Ok(XmlEvent::StartElement {
                name, attributes, ..
            }) => stack.push(El {
                name: qualified(name),
                attrs: attributes
                    .into_iter()
                    .map(|a| (qualified(a.name), a.value))
                    .collect(),
                children: Vec::new(),
                line: reader.position().row as usize + 1,
            }),
            Ok(XmlEvent::EndElement { .. }) => {
                // the parser has matched it with its start tag, so the document stays below it
                if stack.len() > 1 {
                    let el = stack.pop().unwrap_or_default();
                    if let Some(parent) = stack.last_mut() {
                        parent.children.push(el);
                    }
                }
            }
            Ok(XmlEvent::EndDocument) => break,
            Ok(_) => {}
            Err(e) => {
                let p = e.position();
                let open: Vec<(&str, Option<&str>, usize)> = stack[1..]
                    .iter()
                    .map(|el| (el.name.as_str(), el.attr("name"), el.line))
                    .collect();
                return Err(syntax_error(
                    text,
                    p.row as usize + 1,
                    p.column as usize + 1,
                    e.msg(),
                    &open,
                ));
            }
        }
    }
    stack
        .pop()
        .and_then(|mut doc| doc.children.pop())
        .ok_or_else(|| Error::Xml("no root element".into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_attributes_and_lines() {
        let text = "<?xml version=\"1.0\"?>\n<!-- <x/> -->\n<robot name=\"r\" xmlns:d=\"urn:d\">\n  <link name=\"a\"/>text\n  <d:ball d:v=\"1 2 3\">\n    <inner/>\n  </d:ball>\n</robot>\n";
        let root = parse(text).expect("well-formed");
        assert_eq!((root.name.as_str(), root.line), ("robot", 3));
        assert_eq!(root.attr("name"), Some("r"));
        let names: Vec<&str> = root.children.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["link", "d:ball"]);
        assert_eq!(root.children[1].line, 5);
        assert_eq!(root.children[1].attr("d:v"), Some("1 2 3"));
        assert_eq!(root.children[1].children[0].line, 6);
        assert_eq!(root.children_named("link").count(), 1);
        assert!(root.child("inner").is_none());
    }

    #[test]
    fn entities_are_replaced() {
        let root = parse("<robot name=\"a&lt;b&amp;&#x41;\"/>").expect("well-formed");
        assert_eq!(root.attr("name"), Some("a<b&A"));
    }

    #[test]
    fn a_closing_tag_that_does_not_match_names_the_open_element() {
        // <link name="arm"> opened on line 2 is still open at </robot> on line 4
        let text = "<robot name=\"r\">\n  <link name=\"arm\">\n  <joint name=\"j\"/>\n</robot>\n";
        let msg = parse(text).expect_err("not nested").to_string();
        assert!(
            msg.contains("line 4: </robot> closes <link name=\"arm\">")
                && msg.contains("opened at line 2"),
            "{msg}"
        );
    }

    #[test]
    fn two_root_elements_are_refused() {
        let msg = parse("<robot name=\"a\"/>\n<robot name=\"b\"/>\n")
            .expect_err("two roots")
            .to_string();
        assert!(msg.contains("line 2"), "{msg}");
    }
}
