//! The parameter tables of a gear train: its stages with their speeds, each planetary stage's bodies, the
//! parallel stages' gears, the lumped inertias and the shafts.

use crate::model::train::{kinematics, MemberRef, StageKind, TrainParams};
use crate::present::{Cell, Column, Table};

/// The train's tables, in the report's parameter section.
pub fn tables(t: &TrainParams) -> Vec<Table> {
    let speeds = kinematics::solve(t).ok();
    let ratio = |m: MemberRef| speeds.as_ref().map_or(f64::NAN, |s| s.ratio(m));
    let col = Column::keyed;
    let mut stages = Vec::new();
    let stepped = (0..t.stages.len()).any(|s| t.planetary(s).and_then(|p| p.gear.teeth).is_some_and(|z| z.stepped()));
    for (si, s) in t.stages.iter().enumerate() {
        match &s.kind {
            StageKind::Planetary(p) => {
                let z = p.gear.teeth.expect("a train's planetary stage has teeth");
                let at = |member| ratio(MemberRef::Central { stage: si, member });
                use crate::model::train::Central::{Carrier, Ring, Sun};
                stages.push(vec![
                    Cell::text(&s.name),
                    Cell::text(format!(
                        "planetary, {} {}planets, {} fixed",
                        p.gear.planet_count(),
                        if z.stepped() { "stepped " } else { "" },
                        p.fixed.name()
                    )),
                    Cell::text(match z.planet_ring {
                        Some(z2) => format!("{} / {}·{} / {}", z.sun, z.planet, z2, z.ring),
                        None => format!("{} / {} / {}", z.sun, z.planet, z.ring),
                    }),
                    Cell::sig(at(Carrier), 6),
                    Cell::sig(at(Sun), 6),
                    if p.gear.remove_ring { Cell::missing("removed") } else { Cell::sig(at(Ring), 6) },
                ]);
            }
            StageKind::Parallel(p) => {
                let g = |i: usize| ratio(MemberRef::Gear { stage: si, gear: i });
                let last = p.gears.len() - 1;
                let idlers: Vec<&str> = p.gears[1..last].iter().map(|g| g.name.as_str()).collect();
                stages.push(vec![
                    Cell::text(&s.name),
                    Cell::text(match idlers.len() {
                        0 => format!("parallel: gear 1 {}, gear 2 {}", p.gears[0].name, p.gears[1].name),
                        n => format!(
                            "parallel: gear 1 {}, {} {}, gear 2 {}",
                            p.gears[0].name,
                            if n == 1 { "idler" } else { "idlers" },
                            idlers.join(", "),
                            p.gears[last].name
                        ),
                    }),
                    Cell::text(p.gears.iter().map(|g| g.teeth.to_string()).collect::<Vec<_>>().join(" / ")),
                    Cell::missing("—"),
                    Cell::sig(g(0), 6),
                    Cell::sig(g(last), 6),
                ]);
            }
        }
    }
    let layout = Table::new(
        format!(
            "Train stages and their members' speeds per unit speed of the input `{}` (negative: turning against it); `{}` turns {} times the input{}",
            t.member_name(t.input),
            t.member_name(t.output),
            speeds.as_ref().map_or("–".into(), |s| crate::num::sig(s.ratio(t.output), 6)),
            if stepped { "; teeth sun / planet / ring, a stepped planet's as sun-side·ring-side step" } else { "" }
        ),
        vec![
            col("Stage", "stage"),
            col("Type", "type"),
            col("Teeth", "teeth"),
            col("Carrier", "carrier_speed_ratio"),
            col("Sun or gear 1", "sun_speed_ratio"),
            col("Ring or gear 2", "ring_speed_ratio"),
        ],
        stages,
    );
    let mut out = vec![layout];
    out.extend(parts_table(t));
    out
}

/// The lumped inertias, shafts and parallel gears, if the train has any.
fn parts_table(t: &TrainParams) -> Option<Table> {
    let col = Column::keyed;
    let mut parts = Vec::new();
    for l in &t.inertias {
        parts.push(vec![
            Cell::text(&l.name),
            Cell::text("inertia"),
            Cell::sig(l.inertia, 5),
            Cell::sig(l.torsion.k, 4),
            Cell::sig(l.torsion.c(l.inertia), 4),
        ]);
    }
    for s in &t.shafts {
        parts.push(vec![
            Cell::text(&s.name),
            Cell::text(format!("shaft {} – {}", t.member_name(s.ends[0]), t.member_name(s.ends[1]))),
            Cell::missing(""),
            Cell::sig(s.k, 4),
            Cell::sig(s.c, 4),
        ]);
    }
    for s in &t.stages {
        if let StageKind::Parallel(p) = &s.kind {
            for g in &p.gears {
                let j = g.body.inertia_r2 * g.base_radius * g.base_radius;
                parts.push(vec![
                    Cell::text(format!("{}.{}", s.name, g.name)),
                    Cell::text(format!(
                        "gear, m = {} kg, r_b = {} mm, bearing {} N/m",
                        crate::num::sig(g.body.mass, 4),
                        crate::num::sig(g.base_radius * 1e3, 5),
                        crate::num::sig(g.body.x.k, 3)
                    )),
                    Cell::sig(j, 5),
                    Cell::missing(""),
                    Cell::missing(""),
                ]);
            }
            for j in 0..p.mesh_count() {
                parts.push(vec![
                    Cell::text(match p.mesh_count() {
                        1 => format!("{}: mesh", s.name),
                        _ => format!("{}: {} mesh", s.name, p.mesh_name(j)),
                    }),
                    Cell::text(format!(
                        "k = {} N/m, α = {}°",
                        crate::num::sig(p.mesh.k, 4),
                        crate::num::sig(p.pressure_angle_deg, 4)
                    )),
                    Cell::missing(""),
                    Cell::missing(""),
                    Cell::sig(p.mesh_c(j), 4),
                ]);
            }
        }
    }
    (!parts.is_empty()).then(|| {
        Table::new(
            "Lumped inertias, shafts and parallel gears (torsional values in N·m/rad and N·m·s/rad; a mesh's damping in N·s/m)",
            vec![col("Part", "part"), col("What", "what"), col("Inertia (kg·m²)", "inertia_kg_m2"), col("k", "k"), col("c", "c")],
            parts,
        )
    })
}
