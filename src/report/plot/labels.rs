//! Text placement without overlap. A label's extent is estimated from its font size and
//! character count (width 0.6 × size per character, height 1.2 × size, in pixels after
//! plotters' 1/1.24 font scaling); a label is drawn at the first candidate position whose
//! box is inside the allowed area and meets no box already placed, or not at all.

/// A pixel box: (left, top, right, bottom).
pub type PixelBox = (f64, f64, f64, f64);

/// Plotters writes font size s as s/1.24 px.
pub fn pixel_size(font: f64) -> f64 {
    font / 1.24
}

/// The estimated box of `text` in font size `font` whose top-left corner is at `at`.
pub fn extent(text: &str, font: f64, at: (i32, i32)) -> PixelBox {
    let px = pixel_size(font);
    let w = 0.6 * px * text.chars().count() as f64;
    let (x, y) = (at.0 as f64, at.1 as f64);
    (x, y - 0.1 * px, x + w, y + 1.1 * px)
}

fn meets(a: &PixelBox, b: &PixelBox) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

/// The boxes placed so far, within an allowed area.
pub struct Placer {
    area: PixelBox,
    placed: Vec<PixelBox>,
}

impl Placer {
    pub fn new(area: PixelBox) -> Self {
        Self { area, placed: vec![] }
    }

    /// Reserve a box (e.g. a legend) that later labels must avoid.
    pub fn reserve(&mut self, b: PixelBox) {
        self.placed.push(b);
    }

    /// The first of `candidates` (top-left corners) where the label fits, reserved.
    pub fn place(&mut self, text: &str, font: f64, candidates: &[(i32, i32)]) -> Option<(i32, i32)> {
        let a = self.area;
        for &c in candidates {
            let b = extent(text, font, c);
            let inside = b.0 >= a.0 && b.2 <= a.2 && b.1 >= a.1 && b.3 <= a.3;
            if inside && !self.placed.iter().any(|p| meets(p, &b)) {
                self.placed.push(b);
                return Some(c);
            }
        }
        None
    }
}

/// Candidate corners around an anchor point: right-below, right-above, left-below, left-above.
pub fn around(text: &str, font: f64, p: (i32, i32)) -> Vec<(i32, i32)> {
    let b = extent(text, font, (0, 0));
    let (w, h) = ((b.2 - b.0) as i32, (b.3 - b.1) as i32);
    vec![
        (p.0 + 5, p.1 + 3),
        (p.0 + 5, p.1 - h - 3),
        (p.0 - w - 5, p.1 + 3),
        (p.0 - w - 5, p.1 - h - 3),
    ]
}
