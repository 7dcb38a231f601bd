//! A small XML tree on top of quick-xml, for GIFTI and VTU (both are shallow documents whose
//! bulk data is text inside a few elements).
use quick_xml::events::Event;
use quick_xml::Reader;

use crate::error::{Error, ErrorKind, Location, Result};

#[derive(Debug, Default)]
pub(crate) struct Node {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
    pub text: String,
    /// Byte offset of the start tag.
    pub offset: u64,
}

impl Node {
    pub(crate) fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    pub(crate) fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }
    pub(crate) fn children_named<'a>(
        &'a self,
        name: &'a str,
    ) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }
    pub(crate) fn loc(&self) -> Location {
        Location::Byte(self.offset)
    }
}

fn xml_err(pos: u64, e: impl std::fmt::Display) -> Error {
    Error::byte(
        pos,
        ErrorKind::Syntax {
            expected: "well-formed XML".into(),
            found: format!("{e}"),
        },
    )
}

/// Parses a document; returns its root element.
pub(crate) fn parse(bytes: &[u8]) -> Result<Node> {
    let mut reader = Reader::from_reader(bytes);
    reader.config_mut().trim_text(false);
    let mut buf = Vec::new();
    let mut stack: Vec<Node> = vec![Node::default()];
    loop {
        let pos = reader.buffer_position();
        let ev = reader
            .read_event_into(&mut buf)
            .map_err(|e| xml_err(pos, e))?;
        match ev {
            Event::Start(e) => {
                stack.push(element(&e, pos)?);
            }
            Event::Empty(e) => {
                let n = element(&e, pos)?;
                stack.last_mut().expect("root").children.push(n);
            }
            Event::End(_) => {
                if stack.len() < 2 {
                    return Err(xml_err(pos, "a closing tag without an opening one"));
                }
                let n = stack.pop().expect("checked");
                stack.last_mut().expect("root").children.push(n);
            }
            Event::Text(t) => {
                let s = t.unescape().map_err(|e| xml_err(pos, e))?;
                stack.last_mut().expect("root").text.push_str(&s);
            }
            Event::CData(c) => {
                let s = String::from_utf8_lossy(&c);
                stack.last_mut().expect("root").text.push_str(&s);
            }
            Event::Eof => break,
            _ => {}
        }
        buf.clear();
    }
    if stack.len() != 1 {
        let pos = reader.buffer_position();
        return Err(Error::byte(
            pos,
            ErrorKind::Truncated {
                what: format!(
                    "the XML element <{}>",
                    stack.last().map(|n| n.name.as_str()).unwrap_or("")
                ),
            },
        ));
    }
    let mut root = stack.pop().expect("one");
    root.children.pop().ok_or_else(|| {
        Error::byte(
            0,
            ErrorKind::Truncated {
                what: "the XML document (no root element)".into(),
            },
        )
    })
}

fn element(e: &quick_xml::events::BytesStart<'_>, offset: u64) -> Result<Node> {
    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    let mut attrs = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| xml_err(offset, err))?;
        let k = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let v = a
            .unescape_value()
            .map_err(|err| xml_err(offset, err))?
            .into_owned();
        attrs.push((k, v));
    }
    Ok(Node {
        name,
        attrs,
        children: Vec::new(),
        text: String::new(),
        offset,
    })
}

/// Escapes text for an attribute or element body.
pub(crate) fn escape(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}
