//! Clipping of polylines to a rectangle in data coordinates (Liang–Barsky per segment), so
//! that a zoomed panel draws only what lies inside it.

/// The pieces of `line` inside `[x0, x1] × [y0, y1]`.
pub fn polyline(line: &[(f64, f64)], x0: f64, x1: f64, y0: f64, y1: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![];
    let mut open = false;
    for w in line.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        let mut visible = true;
        for (p, q) in [(-dx, a.0 - x0), (dx, x1 - a.0), (-dy, a.1 - y0), (dy, y1 - a.1)] {
            if p == 0.0 {
                if q < 0.0 {
                    visible = false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if !visible || t0 > t1 {
            open = false;
            continue;
        }
        let s = (a.0 + t0 * dx, a.1 + t0 * dy);
        let e = (a.0 + t1 * dx, a.1 + t1 * dy);
        if !open || t0 > 0.0 {
            out.push(vec![s]);
        }
        out.last_mut().expect("a piece is open").push(e);
        open = t1 >= 1.0;
    }
    out
}

/// Whether a point lies in the rectangle.
pub fn inside(p: (f64, f64), x0: f64, x1: f64, y0: f64, y1: f64) -> bool {
    p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1
}
