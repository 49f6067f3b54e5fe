//! Reading SVG files in tests: attributes and the boxes of filled rectangles.

/// A box (x0, y0, x1, y1) in SVG pixels.
pub type Box4 = (f64, f64, f64, f64);

/// A numeric attribute (0 when missing).
pub fn attr(n: &roxmltree::Node, a: &str) -> f64 {
    n.attribute(a).and_then(|v| v.parse().ok()).unwrap_or(0.0)
}

/// The boxes of every `<rect>` with this fill.
pub fn rects(svg: &str, fill: &str) -> Vec<Box4> {
    let doc = roxmltree::Document::parse(svg).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("rect") && n.attribute("fill") == Some(fill))
        .map(|n| {
            let (x, y) = (attr(&n, "x"), attr(&n, "y"));
            (x, y, x + attr(&n, "width"), y + attr(&n, "height"))
        })
        .collect()
}
