//! Network figures (cementation only, no moduli solve): Fig. 5 (z and x₁ vs h0) and
//! Figs. 7–8 (⟨k_n⟩, ⟨k_t⟩ and ⟨k_t⟩/⟨k_n⟩ vs a/d), on every available pack, through
//! [`Engine::network`] (one engine per pack set: its packs and builders stay cached).

use super::plot::{Figure, LegendEntry, Marker, Panel, Series};
use super::{PackSet, mean_std};
use crate::bond::BondModelKind;
use crate::error::Result;
use crate::material::Materials;
use crate::network::{Morphology, NetworkStats};
use crate::scenario::{Engine, Scenario};

/// Statistics of bridging (α, h0) on each sample of `set`, `model` bonds, hydrate cement,
/// c0 = 1.
fn stats(
    engine: &mut Engine,
    set: &PackSet,
    model: BondModelKind,
    alpha: f64,
    h0_d: f64,
) -> Result<Vec<NetworkStats>> {
    let s = Scenario {
        source: set.source.clone(),
        morphology: Morphology::Bridging { alpha, h0_d },
        materials: Materials::HYDRATE,
        model,
        c0: 1.0,
        ..Scenario::default()
    };
    set.samples
        .iter()
        .map(|&k| Ok(engine.network(&s, k)?.stats))
        .collect()
}

/// A series of `f(stats)` (mean ± std over samples) against `xs`.
fn series(label: String, pts: Vec<(f64, Vec<f64>)>) -> Series {
    let (points, err): (Vec<(f64, f64)>, Vec<f64>) = pts
        .into_iter()
        .map(|(x, v)| {
            let (m, s) = mean_std(&v);
            ((x, m), s)
        })
        .unzip();
    Series {
        label,
        points,
        err: err.iter().any(|&e| e > 0.0).then_some(err),
        ..Series::default()
    }
}

/// Fig. 5: (a) z and (b) x₁ vs h0/d ∈ [0, 0.1] (`n` points), bridging (z does not depend
/// on α), one curve per pack.
pub fn fig5(sets: &[PackSet], n: usize) -> Result<Figure> {
    let hs: Vec<f64> = (0..n).map(|k| 0.1 * k as f64 / (n - 1) as f64).collect();
    let mut pz = Panel {
        title: "(a) coordination number".into(),
        x_label: "h0 / d".into(),
        y_label: "z".into(),
        ..Panel::default()
    };
    let mut px = Panel {
        title: "(b) fraction of discarded grains".into(),
        x_label: "h0 / d".into(),
        y_label: "x1".into(),
        ..Panel::default()
    };
    for set in sets {
        let mut engine = Engine::new();
        let (mut z, mut x1) = (Vec::new(), Vec::new());
        for &h in &hs {
            let st = stats(&mut engine, set, BondModelKind::Fit, 0.2, h)?;
            z.push((h, st.iter().map(|s| s.z).collect()));
            x1.push((h, st.iter().map(|s| s.x1).collect()));
        }
        pz.series.push(series(set.label.clone(), z));
        px.series.push(series(set.label.clone(), x1));
    }
    Ok(Figure {
        id: "fig5".into(),
        caption:
            "Fig. 5 — bridging cementation (topology only); z after pruning, x1 = pruned fraction."
                .into(),
        panels: vec![pz, px],
        ..Figure::default()
    })
}

/// h0/d values of Figs. 7–8.
pub const H0_78: [f64; 3] = [0.0, 0.01, 0.05];

/// Figs. 7 and 8: ⟨k_n⟩, ⟨k_t⟩ (Ẽ_g R) and their ratio vs a/d for α ∈ [0.06, 0.6]
/// (`n` points) and h0 ∈ [`H0_78`], hydrate cement: Appendix A fit bonds (lines) and the
/// slab model of section 4 (markers, through its table, `BondModelKind::Table`, within 1e-3
/// of the slab), in the same colour. The paper normalises by 2πR M_c = π²Λ_n Ẽ_g R =
/// 1.015 Ẽ_g R (eq. 5) for hydrate cement: the same curves within 1.5 %.
pub fn fig7_8(sets: &[PackSet], n: usize) -> Result<(Figure, Figure)> {
    let alphas: Vec<f64> = (0..n)
        .map(|k| 0.06 + 0.54 * k as f64 / (n - 1) as f64)
        .collect();
    let panel = |t: &str, y: &str| Panel {
        title: t.into(),
        x_label: "a / d".into(),
        y_label: y.into(),
        ..Panel::default()
    };
    let (mut pn, mut pt, mut pr) = (
        panel("(a) mean normal stiffness", "<k_n> / (Eg~ R)"),
        panel("(b) mean tangential stiffness", "<k_t> / (Eg~ R)"),
        panel("<k_t>/<k_n>", "<k_t> / <k_n>"),
    );
    let mut colour = 0;
    // Legend: one line per pack and h0 (fit); the slab dots share the colour.
    let mut legend = Vec::new();
    for set in sets {
        let mut engine = Engine::new();
        for h in H0_78 {
            for model in [BondModelKind::Fit, BondModelKind::Table] {
                let (mut kn, mut kt, mut r) = (Vec::new(), Vec::new(), Vec::new());
                for &a in &alphas {
                    let st = stats(&mut engine, set, model, a, h)?;
                    kn.push((a / 2.0, st.iter().map(|s| s.kn_mean_egr).collect()));
                    kt.push((a / 2.0, st.iter().map(|s| s.kt_mean_egr).collect()));
                    r.push((a / 2.0, st.iter().map(|s| s.kt_over_kn).collect()));
                }
                let fit = model == BondModelKind::Fit;
                let label = format!("{} h0/d={h}{}", set.label, if fit { "" } else { " slab" });
                if fit {
                    legend.push(LegendEntry {
                        label: label.clone(),
                        color: Some(colour),
                        shape: None,
                        line: true,
                    });
                }
                let style = |mut s: Series| {
                    s.color = Some(colour);
                    s.markers = !fit;
                    s
                };
                pn.series.push(style(series(label.clone(), kn)));
                pt.series.push(style(series(label.clone(), kt)));
                pr.series.push(style(series(label, r)));
            }
            colour += 1;
        }
    }
    let cap = |n: u8| {
        format!(
            "Fig. {n} — bridging, hydrate cement; lines: Appendix A fit bonds, dots: slab model \
             (section 4, tabulated), same colour = same pack and h0."
        )
    };
    legend.push(LegendEntry {
        label: "dots: slab model".into(),
        color: None,
        shape: Some(Marker::Circle),
        line: false,
    });
    Ok((
        Figure {
            id: "fig7".into(),
            caption: cap(7),
            panels: vec![pn, pt],
            legend: legend.clone(),
            ..Figure::default()
        },
        Figure {
            id: "fig8".into(),
            caption: cap(8),
            panels: vec![pr],
            legend,
            ..Figure::default()
        },
    ))
}
