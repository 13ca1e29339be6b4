//! A minimal indented XML writer for the MJCF text: elements, attributes, one comment. No I/O.

use std::fmt::Write;

/// A number as MJCF reads it: the shortest text that parses back to the same `f64` (so nothing
/// is lost between our closed forms and MuJoCo's compiler), `0` for ±0, exponent form for very
/// small or very large magnitudes.
///
/// ```
/// use vertebra::mjcf::number;
/// assert_eq!(number(0.5), "0.5");
/// assert_eq!(number(-0.0), "0");
/// assert_eq!(number(1e-17), "1e-17");
/// assert_eq!(number(std::f64::consts::FRAC_1_SQRT_2).parse::<f64>().unwrap(), std::f64::consts::FRAC_1_SQRT_2);
/// ```
pub fn number(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Several numbers separated by spaces (a vector attribute).
pub(crate) fn numbers(xs: &[f64]) -> String {
    xs.iter().map(|&x| number(x)).collect::<Vec<_>>().join(" ")
}

/// Text that is safe inside an XML comment: no `--` (forbidden there) and no trailing `-`.
pub(crate) fn comment_safe(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c == '-' && out.ends_with('-') {
            out.push(' ');
        }
        out.push(c);
    }
    if out.ends_with('-') {
        out.push(' ');
    }
    out
}

/// Text that is safe inside a double-quoted attribute value.
fn attribute_safe(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The document being written.
pub(crate) struct Xml {
    text: String,
    depth: usize,
}

impl Xml {
    pub(crate) fn new() -> Self {
        Xml {
            text: String::with_capacity(16 * 1024),
            depth: 0,
        }
    }

    fn line_start(&mut self) {
        for _ in 0..self.depth {
            self.text.push_str("  ");
        }
    }

    fn tag(&mut self, name: &str, attributes: &[(&str, String)], end: &str) {
        self.line_start();
        let _ = write!(self.text, "<{name}");
        for (key, value) in attributes {
            let _ = write!(self.text, " {key}=\"{}\"", attribute_safe(value));
        }
        self.text.push_str(end);
        self.text.push('\n');
    }

    /// `<name a="..."/>`.
    pub(crate) fn empty(&mut self, name: &str, attributes: &[(&str, String)]) {
        self.tag(name, attributes, "/>");
    }

    /// `<name a="...">`, then indents.
    pub(crate) fn open(&mut self, name: &str, attributes: &[(&str, String)]) {
        self.tag(name, attributes, ">");
        self.depth += 1;
    }

    /// `</name>`.
    pub(crate) fn close(&mut self, name: &str) {
        self.depth = self.depth.saturating_sub(1);
        self.line_start();
        let _ = writeln!(self.text, "</{name}>");
    }

    /// A comment of several lines, made safe.
    pub(crate) fn comment(&mut self, lines: &[String]) {
        self.line_start();
        self.text.push_str("<!--\n");
        for line in lines {
            self.line_start();
            let _ = writeln!(self.text, "  {}", comment_safe(line));
        }
        self.line_start();
        self.text.push_str("-->\n");
    }

    pub(crate) fn finish(self) -> String {
        self.text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_never_hold_a_double_hyphen() {
        assert_eq!(comment_safe("a--b"), "a- -b");
        assert_eq!(comment_safe("x-"), "x- ");
        assert!(!comment_safe("----").contains("--"));
    }

    #[test]
    fn attributes_are_escaped() {
        let mut x = Xml::new();
        x.empty("a", &[("b", "1<2 & \"q\"".into())]);
        assert_eq!(x.finish(), "<a b=\"1&lt;2 &amp; &quot;q&quot;\"/>\n");
    }
}
