//! Self-contained HTML pages: inline CSS, no JavaScript and no network fetch. Plots are
//! inlined into the page ([`Page::svg`]: the SVG markup without its XML prolog, inside a
//! `<figure>` with the caption below it), so the page alone shows everything; the same SVG
//! files are written beside the page for use elsewhere. Element ids inside an inlined SVG
//! (plotters emits none today) are prefixed with the figure's file stem, so two figures
//! on one page never share an id.

use std::fmt::Write;

/// Escape text for HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1200px;color:#222;padding:0 1em}\
h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:right}\
th{background:#f3f3f3}td.l,th.l{text-align:left}.bad{color:#b00;font-weight:bold}.ok{color:#070}\
.note{color:#555;font-size:.9em}img{max-width:100%;border:1px solid #ddd;margin:.5em 0}\
figure{margin:1em 0}figure svg{max-width:100%;height:auto;border:1px solid #ddd}figcaption{color:#444;font-size:.9em;max-width:60em}\
.warnings{border:1px solid #e0a000;background:#fff8e6;padding:.3em 1em;margin:1em 0}code{background:#f5f5f5;padding:0 .2em}";

/// A page under construction.
pub struct Page {
    body: String,
    title: String,
}

impl Page {
    pub fn new(title: &str) -> Self {
        Self {
            body: String::new(),
            title: title.to_string(),
        }
    }
    pub fn h1(&mut self, t: &str) {
        let _ = writeln!(self.body, "<h1>{}</h1>", esc(t));
    }
    pub fn h2(&mut self, t: &str) {
        let _ = writeln!(self.body, "<h2>{}</h2>", esc(t));
    }
    /// A paragraph of already-escaped HTML.
    pub fn raw(&mut self, html: &str) {
        self.body.push_str(html);
        self.body.push('\n');
    }
    pub fn p(&mut self, t: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", esc(t));
    }
    /// An inlined SVG figure (`svg` is the content of `file`), with an escaped caption;
    /// the file name is given in the caption so the figure can be found beside the page.
    pub fn svg(&mut self, file: &str, svg: &str, caption: &str) {
        let stem = file.trim_end_matches(".svg");
        let _ = writeln!(
            self.body,
            "<figure id=\"fig-{}\">{}<figcaption>{} <span class=\"note\">(<a href=\"{}\">{}</a>)</span></figcaption></figure>",
            esc(stem),
            inline_svg(svg, stem),
            esc(caption),
            esc(file),
            esc(file)
        );
    }
    /// A table; the first column is left-aligned. Cells are escaped.
    pub fn table(&mut self, header: &[&str], rows: &[Vec<String>]) {
        let mut t = String::from("<table><tr>");
        for (k, h) in header.iter().enumerate() {
            let _ = write!(t, "<th{}>{}</th>", if k == 0 { " class=\"l\"" } else { "" }, esc(h));
        }
        t.push_str("</tr>\n");
        for r in rows {
            t.push_str("<tr>");
            for (k, c) in r.iter().enumerate() {
                let _ = write!(t, "<td{}>{}</td>", if k == 0 { " class=\"l\"" } else { "" }, esc(c));
            }
            t.push_str("</tr>\n");
        }
        t.push_str("</table>");
        self.raw(&t);
    }
    pub fn finish(self) -> String {
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{STYLE}</style></head>\n<body>\n{}</body></html>\n",
            esc(&self.title),
            self.body
        )
    }
}

/// SVG markup ready to sit inside HTML: the XML prolog (`<?xml … ?>`), any doctype and the
/// root's `xmlns` (implied in HTML) removed, and every `id="…"` (with its `#…` references) prefixed with `prefix-`.
pub fn inline_svg(svg: &str, prefix: &str) -> String {
    let start = svg.find("<svg").unwrap_or(0);
    // The HTML parser puts <svg> in the SVG namespace itself: the page names no URL.
    let body = svg[start..]
        .trim_end()
        .replacen(" xmlns=\"http://www.w3.org/2000/svg\"", "", 1);
    let body = body.as_str();
    if !body.contains(" id=\"") {
        return body.to_string();
    }
    let mut ids: Vec<&str> = vec![];
    let mut rest = body;
    while let Some(k) = rest.find(" id=\"") {
        let tail = &rest[k + 5..];
        let end = tail.find('"').unwrap_or(tail.len());
        ids.push(&tail[..end]);
        rest = &tail[end..];
    }
    ids.sort_unstable();
    ids.dedup();
    let mut out = body.to_string();
    for id in ids {
        out = out
            .replace(&format!(" id=\"{id}\""), &format!(" id=\"{prefix}-{id}\""))
            .replace(&format!("#{id}\""), &format!("#{prefix}-{id}\""))
            .replace(&format!("#{id})"), &format!("#{prefix}-{id})"));
    }
    out
}

/// A number with `digits` significant decimals, or "–".
pub fn num(v: Option<f64>, decimals: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.decimals$}"),
        _ => "–".into(),
    }
}
