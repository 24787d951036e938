//! The figures of a difference page: for every family of moved numbers (the lists a path names with its
//! indices left free, e.g. `branches[*].frequencies_hz` of a Campbell diagram, `curves[*].speeds[*].magnitude`
//! of an FRF, `recordings[*].channels.x` of a spectrum, `poles[*]` of a pole map) one chart with every
//! member of the family, the golden curves in light grey under the new ones. A list of numbers is drawn over
//! the list beside it that is its abscissa (a field of the same length whose name ends in `_rpm`, `_hz` or
//! `_s`, rising, in the same object or one that holds it), or over its index; a list of pairs is drawn as
//! points (real against imaginary part of poles); single numbers of a family as points over their place in it.

use crate::expect::regression::{Change, Difference};
use crate::plot::{Plot, Series, Style, XyPlot, GOLDEN};
use serde_json::Value;

/// At most this many figures per analysis, and this many members per figure.
const MAX_FIGURES: usize = 8;
const MAX_MEMBERS: usize = 48;

#[derive(Debug, Clone, PartialEq)]
enum Step {
    Field(String),
    Index(usize),
    All,
}

/// A path of the comparison (`a.b[3][2].c`) as steps; with `free`, every index becomes `[*]`.
fn steps(path: &str, free: bool) -> Vec<Step> {
    let mut v = Vec::new();
    for part in path.split('.').filter(|p| !p.is_empty()) {
        let (name, rest) = part.split_at(part.find('[').unwrap_or(part.len()));
        if !name.is_empty() {
            v.push(Step::Field(name.to_string()));
        }
        for i in rest.split('[').filter(|s| !s.is_empty()) {
            let i = i.trim_end_matches(']');
            v.push(match i.parse() {
                Ok(n) if !free => Step::Index(n),
                _ => Step::All,
            });
        }
    }
    v
}

/// The members of a family: (the containers from the root down to the member, the member).
fn expand<'a>(root: &'a Value, steps: &[Step]) -> Vec<(Vec<&'a Value>, &'a Value)> {
    let mut cur: Vec<(Vec<&Value>, &Value)> = vec![(Vec::new(), root)];
    for s in steps {
        let mut next = Vec::new();
        for (chain, v) in cur {
            let mut chain = chain.clone();
            chain.push(v);
            match (s, v) {
                (Step::Field(f), Value::Object(o)) => next.extend(o.get(f).map(|x| (chain.clone(), x))),
                (Step::Index(i), Value::Array(a)) => next.extend(a.get(*i).map(|x| (chain.clone(), x))),
                (Step::All, Value::Array(a)) => next.extend(a.iter().map(|x| (chain.clone(), x))),
                _ => {}
            }
        }
        cur = next;
    }
    cur
}

fn numbers(v: &Value) -> Option<Vec<f64>> {
    let a = v.as_array()?;
    let x: Vec<f64> = a.iter().map(|e| e.as_f64().unwrap_or(f64::NAN)).collect();
    (a.iter().all(|e| e.is_number() || e.is_null()) && x.len() >= 2).then_some(x)
}

fn pairs(v: &Value) -> Option<Vec<(f64, f64)>> {
    v.as_array()?
        .iter()
        .map(|p| match p.as_array().map(Vec::as_slice) {
            Some([a, b]) => Some((a.as_f64()?, b.as_f64()?)),
            _ => None,
        })
        .collect()
}

/// The abscissa of a list of `len` numbers held by the innermost of `chain`: (its field name, values). A
/// grid (evenly or geometrically spaced, as speeds and frequencies are laid out) is preferred over any
/// other rising list, which may be a quantity of its own (a mode's frequencies over speed).
fn abscissa(chain: &[&Value], own: &str, len: usize) -> Option<(String, Vec<f64>)> {
    let grid = |x: &[f64]| {
        let even = |d: &[f64]| d.iter().all(|v| (v - d[0]).abs() <= 1e-6 * d[0].abs().max(1e-300));
        let steps: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let ratios: Vec<f64> = x.windows(2).filter(|w| w[0] > 0.0).map(|w| w[1] / w[0]).collect();
        even(&steps) || (ratios.len() == steps.len() && even(&ratios))
    };
    let mut rising = None;
    for c in chain.iter().rev() {
        let Some(o) = c.as_object() else { continue };
        for (k, v) in o {
            if k == own || !(k.ends_with("_rpm") || k.ends_with("_hz") || k.ends_with("_s")) {
                continue;
            }
            if let Some(x) = numbers(v).filter(|x| x.len() == len && x.windows(2).all(|w| w[1] > w[0])) {
                if grid(&x) {
                    return Some((k.clone(), x));
                }
                rising.get_or_insert((k.clone(), x));
            }
        }
    }
    rising
}

/// The last field name of a path (`curves[2].speeds[0].magnitude` → `magnitude`).
fn last_field(steps: &[Step]) -> String {
    steps.iter().rev().find_map(|s| if let Step::Field(f) = s { Some(f.clone()) } else { None }).unwrap_or_default()
}

fn pattern(steps: &[Step]) -> String {
    let mut s = String::new();
    for st in steps {
        match st {
            Step::Field(f) if s.is_empty() => s.push_str(f),
            Step::Field(f) => {
                s.push('.');
                s.push_str(f);
            }
            Step::Index(i) => s.push_str(&format!("[{i}]")),
            Step::All => s.push_str("[*]"),
        }
    }
    s
}

type Member<'a> = (Vec<&'a Value>, &'a Value);

/// Adds a series: golden ones grey, new ones in the palette; the first of each side named in the legend.
fn add(plot: &mut XyPlot, side: usize, k: usize, points: Vec<(f64, f64)>, style: Style) {
    let name = match (side, k) {
        (0, 0) => "golden",
        (1, 0) => "new",
        _ => "",
    };
    let colour = if side == 0 { GOLDEN } else { k % 8 };
    plot.series.push(Series { name: name.into(), colour, points, style });
}

/// The members of a family of curves into `plot`, golden under new, each over its abscissa; returns the
/// panel of the change new − golden (where a golden member has the same abscissa).
fn curves(plot: &mut XyPlot, g: &[Member], n: &[Member], own: &str) -> Option<XyPlot> {
    let curve = |(chain, v): &Member| -> Option<(String, Vec<f64>, Vec<f64>)> {
        let y = numbers(v)?;
        let (xk, x) =
            abscissa(chain, own, y.len()).unwrap_or(("index".into(), (0..y.len()).map(|i| i as f64).collect()));
        Some((xk, x, y))
    };
    let mut change = XyPlot::new("", "", format!("new − golden ({own})"), Vec::new());
    change.legend = false;
    for (side, members) in [(0, g), (1, n)] {
        for (k, m) in members.iter().take(MAX_MEMBERS).enumerate() {
            let Some((xk, x, y)) = curve(m) else { continue };
            if side == 1 {
                plot.x_label = xk.clone();
                change.x_label = xk;
                if let Some((_, gx, gy)) = g.get(k).and_then(curve).filter(|(_, gx, _)| *gx == x) {
                    let pts =
                        gx.iter().zip(gy.iter().zip(&y)).map(|(x, (a, b))| (*x, b - a)).filter(|p| p.1.is_finite());
                    change.series.push(Series {
                        name: String::new(),
                        colour: k % 8,
                        points: pts.collect(),
                        style: Style::Line,
                    });
                }
            }
            add(plot, side, k, x.into_iter().zip(y).filter(|p| p.1.is_finite()).collect(), Style::Line);
        }
    }
    let ys = plot.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    plot.y_log = plot.series.iter().all(|s| s.points.iter().all(|p| p.1 > 0.0)) && {
        let (lo, hi) = ys.fold((f64::INFINITY, 0.0f64), |(a, b), y| (a.min(y), b.max(y)));
        hi / lo > 1e3
    };
    change.shows_data().then_some(change)
}

/// A chart of one family, golden under new (for curves, with the change new − golden in a panel below,
/// since a change of a fraction of a per cent leaves the two curves on top of each other); `None` where
/// its members are not numbers.
fn family(golden: &Value, new: &Value, steps: &[Step]) -> Option<Plot> {
    let (g, n) = (expand(golden, steps), expand(new, steps));
    let own = last_field(steps);
    let title = pattern(steps);
    let mut plot = XyPlot::new(title.clone(), "index", own.clone(), Vec::new());
    let first = n.first().or(g.first())?.1;
    // Pairs are complex numbers where the quantity is a pole (`[re, im]`); other two-number lists (a
    // split's two frequencies) are left to the table.
    let poles = own.contains("pole");
    let is_pair = |v: &Value| numbers(v).is_some_and(|x| x.len() == 2);
    let mut delta: Option<XyPlot> = None;
    if n.iter().chain(&g).all(|(_, v)| is_pair(v)) {
        if !poles {
            return None;
        }
        for (side, members) in [(0, &g), (1, &n)] {
            let pts: Vec<(f64, f64)> =
                members.iter().filter_map(|(_, v)| pairs(&Value::Array(vec![(*v).clone()]))).flatten().collect();
            add(&mut plot, side, 0, pts, if side == 0 { Style::Hollow } else { Style::Cross });
        }
        plot.x_label = format!("{own}[0]");
        plot.y_label = format!("{own}[1]");
    } else if numbers(first).is_some_and(|x| x.len() > 2) {
        delta = curves(&mut plot, &g, &n, &own);
    } else if pairs(first).is_some_and(|p| !p.is_empty()) {
        for (side, members) in [(0, &g), (1, &n)] {
            let pts: Vec<(f64, f64)> =
                members.iter().take(MAX_MEMBERS * 8).filter_map(|(_, v)| pairs(v)).flatten().collect();
            add(&mut plot, side, 0, pts, if side == 0 { Style::Hollow } else { Style::Cross });
        }
        plot.x_label = format!("{own}[…][0]");
        plot.y_label = format!("{own}[…][1]");
    } else if first.is_number() && g.len().max(n.len()) > 2 {
        for (side, members) in [(0, &g), (1, &n)] {
            let pts = members.iter().enumerate().filter_map(|(i, (_, v))| Some((i as f64, v.as_f64()?))).collect();
            add(&mut plot, side, 0, pts, if side == 0 { Style::Hollow } else { Style::Cross });
        }
        plot.x_label = format!("place in {title}");
        plot.x_integer = true;
    } else {
        return None;
    }
    if !plot.shows_data() {
        return None;
    }
    Some(match delta {
        Some(d) => Plot::Stack(vec![plot, d]),
        None => Plot::Xy(plot),
    })
}

/// The overlay charts of one analysis's moved numbers (golden and new analysis objects).
pub fn overlays(golden: Option<&Value>, new: Option<&Value>, diffs: &[&Difference]) -> Vec<Plot> {
    let (Some(g), Some(n)) = (golden, new) else { return Vec::new() };
    let mut seen: Vec<Vec<Step>> = Vec::new();
    for d in diffs.iter().filter(|d| d.change == Change::Moved && !d.path.is_empty()) {
        let mut s = steps(&d.path, true);
        // A single number of a list of objects: the family is that field over the list.
        if d.of == 1 && !s.contains(&Step::All) {
            continue;
        }
        // A pair (a complex number, `[re, im]`) in a list: the family is the lists of pairs.
        if matches!(s.last(), Some(Step::All)) && d.of == 2 {
            s.pop();
        }
        if !seen.contains(&s) {
            seen.push(s);
        }
    }
    // Curves and poles first; single numbers over their place only where nothing else is drawn.
    let all: Vec<Plot> = seen.iter().filter_map(|s| family(g, n, s)).collect();
    let scalar = |p: &Plot| matches!(p, Plot::Xy(x) if x.x_integer);
    let some_curve = all.iter().any(|p| !scalar(p));
    all.into_iter().filter(|p| !(some_curve && scalar(p))).take(MAX_FIGURES).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_campbell_family_is_drawn_over_its_speeds_golden_under_new() {
        let g = json!({"speeds_rpm": [0.0, 100.0, 200.0], "branches": [{"frequencies_hz": [1.0, 2.0, 3.0]}, {"frequencies_hz": [5.0, 5.0, 5.0]}]});
        let mut n = g.clone();
        n["branches"][1]["frequencies_hz"] = json!([5.0, 5.5, 6.0]);
        let d = Difference {
            analysis: Some("c".into()),
            path: "branches[1].frequencies_hz".into(),
            change: Change::Moved,
            golden: json!(5.0),
            new: json!(6.0),
            rel: Some(0.2),
            index: Some(2),
            moved: 2,
            of: 3,
        };
        let figs = overlays(Some(&g), Some(&n), &[&d]);
        assert_eq!(figs.len(), 1);
        let Plot::Stack(panels) = &figs[0] else { panic!() };
        let (p, change) = (&panels[0], &panels[1]);
        // The change below: new − golden of each member over the same speeds.
        assert_eq!(change.series[1].points, vec![(0.0, 0.0), (100.0, 0.5), (200.0, 1.0)]);
        assert_eq!(change.series[0].points, vec![(0.0, 0.0), (100.0, 0.0), (200.0, 0.0)]);
        assert_eq!(
            (p.title.as_str(), p.x_label.as_str(), p.y_label.as_str()),
            ("branches[*].frequencies_hz", "speeds_rpm", "frequencies_hz")
        );
        // Both branches, golden (grey) first then new.
        assert_eq!(p.series.len(), 4);
        assert_eq!(p.series.iter().map(|s| s.colour).collect::<Vec<_>>(), vec![GOLDEN, GOLDEN, 0, 1]);
        assert_eq!(p.series[3].points, vec![(0.0, 5.0), (100.0, 5.5), (200.0, 6.0)]);
        assert_eq!(p.series[1].points[2], (200.0, 5.0));
    }

    #[test]
    fn pole_pairs_are_points_and_scalars_are_drawn_over_their_place() {
        let g = json!({"poles": [[[-1.0, 10.0], [-2.0, 20.0]]], "modes": [{"f": 1.0}, {"f": 2.0}, {"f": 3.0}]});
        let mut n = g.clone();
        n["poles"][0][1] = json!([-2.5, 21.0]);
        n["modes"][1]["f"] = json!(2.2);
        let mk = |path: &str, of| Difference {
            analysis: None,
            path: path.into(),
            change: Change::Moved,
            golden: json!(1),
            new: json!(2),
            rel: None,
            index: None,
            moved: 1,
            of,
        };
        let (a, b) = (mk("poles[0][1]", 2), mk("modes[1].f", 1));
        let figs = overlays(Some(&g), Some(&n), &[&a, &b]);
        // The poles are drawn; the single numbers only where nothing else is.
        assert_eq!(figs.len(), 1);
        let Plot::Xy(p) = &figs[0] else { panic!() };
        assert_eq!(p.series[1].points, vec![(-1.0, 10.0), (-2.5, 21.0)]);
        assert_eq!(p.series[1].style, Style::Cross);
        let figs = overlays(Some(&g), Some(&n), &[&b]);
        let Plot::Xy(q) = &figs[0] else { panic!() };
        assert_eq!(q.series[1].points, vec![(0.0, 1.0), (1.0, 2.2), (2.0, 3.0)]);
    }
}
