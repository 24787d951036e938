//! The ranges of a chart's axes: from the data (with room, towards zero where it is near), widened where a
//! range is a single value, and made equal-aspect where a chart asks for it.

use super::{Axis, XyPlot, W};

/// The range an axis shows for data in [lo, hi]: padded 5 % (a constant gets a small symmetric range),
/// from zero when the data are of one sign and zero is nearer than their spread; on a log axis padded by
/// 3 % of the decades shown.
pub(super) fn auto_range(lo: f64, hi: f64, log: bool, towards_zero: bool) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        let (a, b) = (lo.log10(), hi.log10());
        let pad = if b > a { 0.03 * (b - a) } else { 0.1 };
        return (10f64.powf(a - pad), 10f64.powf(b + pad));
    }
    let (mut lo, mut hi) = (lo, hi);
    if towards_zero {
        if lo > 0.0 && lo < hi - lo {
            lo = 0.0;
        } else if hi < 0.0 && -hi < hi - lo {
            hi = 0.0;
        }
    }
    crate::plot::nice_range(lo, hi)
}

/// An axis range that has width: finite ends in order, a range of one value widened as [`auto_range`]
/// widens a constant (and, on a log axis, positive ends).
pub(super) fn spread(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    let ok = lo.is_finite() && hi.is_finite() && hi > lo && (!log || lo > 0.0);
    if ok {
        return (lo, hi);
    }
    let (a, b) = (lo.min(hi), lo.max(hi));
    if log {
        return if a > 0.0 && a.is_finite() { auto_range(a, b, true, false) } else { (1.0, 10.0) };
    }
    crate::plot::nice_range(a, b)
}

/// The finite data of a chart's series on each axis (positive only for a log axis).
pub(super) fn extent(p: &XyPlot, on_x: bool, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &p.series {
        for &(x, y) in &s.points {
            if !(x.is_finite() && y.is_finite()) {
                continue;
            }
            let v = if on_x { x } else { y };
            if log && v <= 0.0 {
                continue;
            }
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    (lo, hi)
}

/// The narrowest a chart's data window can be (its widest margins taken off), px.
pub(super) const MIN_DATA_WIDTH: f64 = W - 260.0;

/// For an equal-aspect chart, before the margins are known: the y range widened about its centre so that
/// its units per pixel are at least those x needs at the narrowest data window, so that x (set by
/// [`square_x`] once the width is known) only ever widens.
pub(super) fn widen_y_to_square(y: &mut Axis, (x0, x1): (f64, f64), height: f64) {
    let per_px = ((y.hi - y.lo) / height).max((x1 - x0) / MIN_DATA_WIDTH);
    let c = 0.5 * (y.lo + y.hi);
    (y.lo, y.hi) = (c - 0.5 * per_px * height, c + 0.5 * per_px * height);
}

/// The x range of an equal-aspect chart of data width `width` px: y's units per pixel, about x's centre.
pub(super) fn square_x(y: &Axis, (x0, x1): (f64, f64), width: f64) -> (f64, f64) {
    let per_px = (y.hi - y.lo) / (y.p0 - y.p1).abs().max(1.0);
    let c = 0.5 * (x0 + x1);
    (c - 0.5 * per_px * width, c + 0.5 * per_px * width)
}
