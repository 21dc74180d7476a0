//! Prints the tables of docs/bond-model.md: mesh convergence of the slab solution, the
//! Appendix A fits against it, a diagnostic of the gap fits, and the two families at
//! touching grains. Not a check (the assertions live in tests/engine/bond_slab.rs,
//! bond_table.rs and bond_paper.rs). Run: `cargo bench --bench bond_report` (about 10 s).

use cempack::bond::Shape;
use cempack::bond::fit::{g1_normal, g1_tangential, g2_normal, g2_tangential};
use cempack::bond::slab::SlabModel;
use std::f64::consts::PI;

/// One of the Appendix A fits: g(β, γ or δ).
type G = fn(f64, f64) -> f64;

/// The β of the fit tables.
const BETAS: [f64; 8] = [0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 17.0, 30.0];
/// The γ of the gap tables.
const GAMMAS: [f64; 7] = [0.0, 0.01, 0.1, 1.0, 10.0, 100.0, 750.0];
/// The δ of the contact tables.
const DELTAS: [f64; 7] = [0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0];

fn shape_name(s: Shape) -> String {
    match s {
        Shape::Gamma(g) => format!("γ={g}"),
        Shape::Delta(d) => format!("δ={d}"),
    }
}

/// The shape of a family's table column: a gap γ or a contact δ.
fn shape(gap: bool, s: f64) -> Shape {
    if gap {
        Shape::Gamma(s)
    } else {
        Shape::Delta(s)
    }
}

/// Table 1: relative error of the plain and Richardson-extrapolated meshes against a
/// 640-ring reference.
fn mesh_convergence() {
    let reference = SlabModel::with_rings(640);
    let cases = [
        (0.0, Shape::Gamma(0.0)),
        (1.0, Shape::Gamma(0.0)),
        (30.0, Shape::Gamma(0.0)),
        (100.0, Shape::Gamma(0.0)),
        (30.0, Shape::Gamma(1.0)),
        (5.0, Shape::Delta(0.5)),
        (35.0, Shape::Delta(0.1)),
        (35.0, Shape::Delta(0.9)),
    ];
    let refs: Vec<f64> = cases.iter().map(|&(b, s)| reference.ratio(b, s)).collect();
    let head: Vec<String> = cases
        .iter()
        .map(|&(b, s)| format!("β={b}, {}", shape_name(s)))
        .collect();
    println!("\n### Mesh convergence (relative error vs 640-ring extrapolated reference)\n");
    println!("| N | method | {} |", head.join(" | "));
    println!("|---|---|{}", "---|".repeat(cases.len()));
    for n in [16, 32, 46, 64, 128, 142] {
        for (name, m) in [
            ("plain", SlabModel::plain(n)),
            ("Richardson", SlabModel::with_rings(n)),
        ] {
            let row: Vec<String> = cases
                .iter()
                .zip(&refs)
                .map(|(&(b, s), r)| format!("{:.1e}", (m.ratio(b, s) / r - 1.0).abs()))
                .collect();
            println!("| {n} | {name} | {} |", row.join(" | "));
        }
    }
    println!("\nreference values: {:?}", refs);
}

/// The table of one fit family against the slab: (1/g) / (k/k^R)_slab on the β × shape grid.
fn fit_table(slab: &SlabModel, name: &str, g: G, shapes: &[f64], gap: bool) {
    println!("\n### Fit / slab, {name}: (1/g) / (k/k^R)_slab\n");
    println!(
        "| β \\ {} | {} |",
        if gap { "γ" } else { "δ" },
        shapes
            .iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(" | ")
    );
    println!("|---|{}", "---|".repeat(shapes.len()));
    for b in BETAS.map(|b| if gap { b } else { b.min(35.0) }) {
        let row: Vec<String> = shapes
            .iter()
            .map(|&s| format!("{:.3}", 1.0 / g(b, s) / slab.ratio(b, shape(gap, s))))
            .collect();
        println!("| {b} | {} |", row.join(" | "));
    }
}

/// Dense statistics of one fit family over its validity range: β ∈ [0, 30 or 35] (41
/// values, ln(1+β) uniform), γ ∈ {0} ∪ [1e-3, 750] log-uniform (31 values) or δ ∈ [0, 1]
/// (31 values).
fn fit_statistics(slab: &SlabModel, g: G, gap: bool) {
    let bmax: f64 = if gap { 30.0 } else { 35.0 };
    let (mut worst, mut sum, mut n, mut at) = (0.0f64, 0.0, 0, (0.0, 0.0));
    for i in 0..41 {
        let b = ((i as f64 / 40.0) * bmax.ln_1p()).exp_m1();
        for j in 0..31 {
            let s = match (gap, j) {
                (true, 0) => 0.0,
                (true, _) => 10f64.powf(-3.0 + (j - 1) as f64 / 29.0 * (750f64.log10() + 3.0)),
                (false, _) => j as f64 / 30.0,
            };
            let dev = (1.0 / g(b, s) / slab.ratio(b, shape(gap, s)) - 1.0).abs();
            sum += dev;
            n += 1;
            if dev > worst {
                worst = dev;
                at = (b, s);
            }
        }
    }
    println!(
        "\nover the validity range ({n} points): max |fit/slab - 1| = {:.1} % at β = {:.2}, {} = {:.3}; mean = {:.1} %",
        100.0 * worst,
        at.0,
        if gap { "γ" } else { "δ" },
        at.1,
        100.0 * sum / n as f64
    );
}

/// Diagnostic (not a correction): the g₁ fits against the slab at 2γ.
fn gap_diagnostic(slab: &SlabModel) {
    for (name, g) in [("g₁ⁿ", g1_normal as G), ("g₁ᵗ", g1_tangential as G)] {
        println!("\n### Diagnostic: {name}(β, γ) against slab(β, 2γ)\n");
        println!(
            "| β \\ γ | {} |",
            GAMMAS
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>()
                .join(" | ")
        );
        println!("|---|{}", "---|".repeat(GAMMAS.len()));
        for b in BETAS {
            let row: Vec<String> = GAMMAS
                .iter()
                .map(|&s| {
                    format!(
                        "{:.3}",
                        1.0 / g(b, s) / slab.ratio(b, Shape::Gamma(2.0 * s))
                    )
                })
                .collect();
            println!("| {b} | {} |", row.join(" | "));
        }
    }
}

/// The two families at touching grains (γ = 0 for g₁, δ = 0 for g₂) and the slab.
fn touching_grains(slab: &SlabModel) {
    println!("\n### Touching grains: γ = 0 (g₁) vs δ = 0 (g₂) vs slab\n");
    println!(
        "| β | 1/g₁ⁿ | 1/g₂ⁿ | 1/g₁ᵗ | 1/g₂ᵗ | slab | slab / soft limit π²/(2β) ln(1+1/γ), γ = 10 |"
    );
    println!("|---|---|---|---|---|---|---|");
    for b in [1.0, 5.0, 10.0, 17.0, 30.0] {
        let s = slab.ratio(b, Shape::Gamma(0.0));
        let soft = slab.ratio(b, Shape::Gamma(10.0)) / (PI * PI / (2.0 * b) * (1.1f64).ln());
        println!(
            "| {b} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.3} |",
            1.0 / g1_normal(b, 0.0),
            1.0 / g2_normal(b, 0.0),
            1.0 / g1_tangential(b, 0.0),
            1.0 / g2_tangential(b, 0.0),
            s,
            soft
        );
    }
}

fn main() {
    mesh_convergence();
    let slab = SlabModel::with_tolerance(1e-5);
    let families: [(&str, G, &[f64], bool); 4] = [
        ("g₁ⁿ (gap, normal)", g1_normal, &GAMMAS, true),
        ("g₁ᵗ (gap, tangential)", g1_tangential, &GAMMAS, true),
        ("g₂ⁿ (contact, normal)", g2_normal, &DELTAS, false),
        ("g₂ᵗ (contact, tangential)", g2_tangential, &DELTAS, false),
    ];
    for (name, g, shapes, gap) in families {
        fit_table(&slab, name, g, shapes, gap);
        fit_statistics(&slab, g, gap);
    }
    gap_diagnostic(&slab);
    touching_grains(&slab);
}
