//! The explain pane's plain words: for every control, results cell and picture that `i`
//! explains, what it is, why it matters and the physical picture, in words a student
//! reads before the paper's terms (the catalogue's definition, formula and equation come
//! after them in the pane).

use crate::tui::state::controls::Control;

/// Keys of the plain-words rows, in the order the pane shows them (first).
pub const KEYS: [&str; 3] = ["in words", "why", "picture"];

/// One entry in plain words.
#[derive(Clone, Copy, Debug)]
pub struct Plain {
    /// What it is, without symbols.
    pub what: &'static str,
    /// Why it matters.
    pub why: &'static str,
    /// The physical picture behind it.
    pub picture: &'static str,
}

const fn p(what: &'static str, why: &'static str, picture: &'static str) -> Plain {
    Plain { what, why, picture }
}

/// The rows (key, text) of an entry, in pane order.
pub fn rows(e: Plain) -> Vec<(String, String)> {
    KEYS.iter()
        .zip([e.what, e.why, e.picture])
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

/// A control in plain words.
pub fn of_control(c: Control) -> Plain {
    match c {
        Control::State => p(
            "which pile of grains is cemented: a test pack, or one of the paper's eight \
             packs made by squeezing grains in different ways",
            "how tightly and how densely the grains were packed before cementing sets how \
             many bonds form",
            "marbles poured loosely, shaken dense or pressed hard, then glued where they touch",
        ),
        Control::Samples => p(
            "one pack, or every copy of the same kind of pack",
            "several copies give a mean and a spread: how much the answer depends on the \
             chance arrangement of grains",
            "the same recipe, poured a few times: no two piles are grain for grain alike",
        ),
        Control::Morphology => p(
            "where the cement sits: as bridges at and near the contacts, or as a coat \
             around each grain",
            "the same amount of cement stiffens far more at the contacts than spread over \
             the surfaces",
            "glue dabbed where marbles touch, against marbles dipped in paint before piling",
        ),
        Control::Alpha => p(
            "how wide each cement bridge is, compared with the grain's radius",
            "a wider bond is stiffer, roughly in proportion to its width: the main knob on \
             the stiffness",
            "the size of the glue spot joining two marbles",
        ),
        Control::H0 => p(
            "how far apart two grains may be and still be joined by cement",
            "a larger range adds bonds between grains that do not touch: more bonds, but \
             each of them is softer",
            "glue bridging small gaps, not only the points where marbles touch",
        ),
        Control::Delta => p(
            "how thick the cement coat around each grain is",
            "a thicker coat joins more neighbours and makes wider bonds",
            "marbles dipped in paint: where two painted marbles meet, the paint joins them",
        ),
        Control::CementShear => p(
            "how stiff the cement is in shear",
            "a softer cement makes softer bonds; a stiffer one gains less and less, as the \
             grains then limit the bond",
            "soft rubbery glue against hard glue between the same marbles",
        ),
        Control::CementPoisson => p(
            "how much the cement bulges sideways when squeezed",
            "a cement that cannot bulge resists squeezing more, so a thin layer is stiffer",
            "a thin layer of rubber squeezed between plates: the less it can bulge, the \
             harder it pushes back",
        ),
        Control::C0 => p(
            "how much each bond resists bending and twisting, not only pushing and sliding",
            "it matters little in a well-connected pack, but can more than double the \
             shear stiffness of a poorly connected one with wide bonds",
            "two marbles glued by a wide spot cannot roll on each other; a point contact can",
        ),
        Control::Grain => p(
            "what the grains are made of",
            "the stiffness of the grains sets the scale of every modulus",
            "glass marbles against softer or stiffer beads",
        ),
        Control::Model => p(
            "how the stiffness of one bond is worked out: a quick formula, a table, or the \
             full calculation of the bond",
            "the fast ways are checked against the full one; the level tag says which was \
             used",
            "one glue spot between two balls, pushed and sheared, solved once and reused",
        ),
    }
}

/// A results cell (by catalogue id) in plain words; `None` for an id without an entry.
pub fn of_quantity(id: &str) -> Option<Plain> {
    Some(match id {
        "z" => p(
            "how many bonds a grain has, on average, among the grains that hold the load",
            "more bonds per grain make a stiffer pack",
            "count the glue joints on each marble that is part of the load-bearing network",
        ),
        "z_star" => p(
            "bonds per grain again, counting only the grains that carry load",
            "loose grains that carry nothing would lower the count without changing the \
             stiffness",
            "ignore the marbles rattling in the holes; count the joints of the rest",
        ),
        "x1" => p(
            "the share of grains that carry no load once cemented",
            "they add weight but no stiffness; many of them mean a loosely held pack",
            "marbles sitting in holes of the network, touching too few others to be held",
        ),
        "saturation" => p(
            "how much of the space between grains the cement fills",
            "it is what a laboratory measures: stiffness against cement content",
            "the volume of glue over the volume of the holes between marbles",
        ),
        "saturation_union" => p(
            "the cement filling again, with bridges that overlap counted once",
            "wide bridges around one grain meet; counting their common part twice would \
             overstate the cement",
            "two glue spots on one marble that run into each other hold one lump of glue",
        ),
        "kn_mean_egr" => p(
            "how stiff a bond is, on average, against pushing the two grains together",
            "bond stiffness times the number of bonds is what makes the pack stiff",
            "the spring between two glued marbles, pressed along the line of centres",
        ),
        "kt_mean_egr" => p(
            "how stiff a bond is, on average, against sliding one grain past the other",
            "sliding stiffness matters most for shear",
            "the same spring, pushed sideways",
        ),
        "bulk_pa" => p(
            "how hard the cemented pack resists being squeezed from all sides",
            "it sets how fast sound travels and how much the rock compacts under load",
            "press a block evenly on every face: a high value barely shrinks",
        ),
        "shear_pa" => p(
            "how hard the cemented pack resists a change of shape",
            "shear waves and the start of failure depend on it",
            "push the top of a block sideways while holding its base",
        ),
        "bulk_uncemented_pa" => p(
            "how hard the same pack resists squeezing before any cement is added",
            "it is the reference the cement's gain is measured against",
            "the marbles held together only by the pressure that packed them, touching at \
             tiny flattened spots",
        ),
        "shear_uncemented_pa" => p(
            "how hard the same pack, uncemented, resists a change of shape",
            "the reference for the cemented shear modulus",
            "the same loose pile, sheared, with only the tiny contacts to resist",
        ),
        "k_over_k0" => p(
            "how many times stiffer the cement makes the pack in squeezing",
            "at low pressure cement can raise the stiffness tenfold or more: the reason \
             cemented sands are so much stiffer",
            "a contact's stiffness grows with its radius: the cement bond's radius a over \
             the tiny pressed contact's radius b (a/b) is roughly the gain",
        ),
        "g_over_g0" => p(
            "how many times stiffer the cement makes the pack in shear",
            "the shear gain can differ from the squeezing gain: bonds also resist sliding \
             and rolling",
            "the same a/b argument: a wide glued spot against a tiny contact resists sliding \
             in proportion to its size",
        ),
        "g_over_k" => p(
            "the shear stiffness over the squeezing stiffness",
            "it tells how the pack deforms, and ties to the ratio of the wave speeds",
            "a pack of unglued balls gives way in shear; glued ones hold their shape",
        ),
        "vp_m_s" => p(
            "the speed of a compression sound wave through the pack",
            "what seismic and ultrasonic measurements see",
            "a tap travels through stiff, light material fastest",
        ),
        "vs_m_s" => p(
            "the speed of a shear wave through the pack",
            "compared with the compression speed it reveals the cement",
            "a sideways shake travelling through the pack",
        ),
        "poisson" => p(
            "how much the pack widens sideways when squeezed along one direction",
            "a small value means a pack that shortens without bulging",
            "squash a sponge and watch its sides",
        ),
        "k_over_kv" => p(
            "the computed squeezing stiffness over the simplest upper estimate",
            "it shows how much the grains' own rearrangement softens the pack",
            "the estimate assumes every grain follows the overall strain; real grains move \
             and turn to relax",
        ),
        "g_over_gv" => p(
            "the computed shear stiffness over the simplest upper estimate",
            "in shear the grains relax much more than in squeezing",
            "grains free to roll and shift give way where a rigid estimate holds",
        ),
        "kr_over_k" => p(
            "a lower estimate of the squeezing stiffness over the computed one",
            "the computed value must lie between the two estimates: a check on the solve",
            "the lower estimate lets the forces, not the motions, follow a simple pattern",
        ),
        "bulk_voigt_pa" => p(
            "a quick upper estimate of the squeezing stiffness, with no calculation of how \
             grains move",
            "it is fast and always too high; the gap to the computed value is the grains' \
             freedom",
            "every grain forced to move exactly as the overall strain says",
        ),
        "shear_voigt_pa" => p(
            "a quick upper estimate of the shear stiffness",
            "too high, much more so in shear than in squeezing",
            "every grain forced along with the overall shear, none allowed to turn",
        ),
        "bulk_dn_pa" => p(
            "a textbook estimate of the squeezing stiffness of cemented sand (Dvorkin and \
             Nur)",
            "rock physicists use it; it holds only for the cases it was built for",
            "a formula for two grains joined by a cement layer, scaled up to a pack",
        ),
        "shear_dn_pa" => p(
            "the same textbook estimate for the shear stiffness",
            "compare it with the computed value to see where the formula holds",
            "the two-grain cement formula, for sideways loading",
        ),
        "k1_over_k0c" => p(
            "how much stiffer in squeezing the pack is when bonds resist bending and \
             twisting than when they do not",
            "close to 1 means the bending stiffness hardly matters here; squeezing feels it \
             only with few bonds and wide ones",
            "glued spots that stop marbles rolling on each other, against spots that let \
             them roll",
        ),
        "g1_over_g0c" => p(
            "the same comparison for the shear stiffness",
            "shear relies on grains not rolling: with few bonds per grain this ratio can \
             exceed 2",
            "a sheared pack of marbles rolls where it can; glue that resists rolling stops it",
        ),
        "zΦ" => p(
            "the stiffness per bond, against how many bonds there are and how dense the pack is",
            "if the dots fall on one line, bonds and density explain the stiffness",
            "a pack is a net of springs: more springs per volume, stiffer net",
        ),
        _ => return None,
    })
}

/// A picture explained full screen (`i` on the forces or the bond picture).
pub fn of_picture(name: &str) -> Option<Plain> {
    Some(match name {
        "forces" => p(
            "how the load is shared among the bonds when the pack is strained",
            "a few bonds carry much more than the others: where breakage starts",
            "chains of grains pushing hard on each other, with quiet regions between them",
        ),
        "bond" => p(
            "what one cement bond does: how it presses on the grain, and how stiff it is",
            "the whole pack's stiffness is built from this one bond",
            "a glue spot between two balls presses hardest at its rim",
        ),
        "zΦ" => p(
            "the stiffness per bond, against how many bonds there are and how dense the pack is",
            "if the dots fall on one line, bonds and density explain the stiffness",
            "a pack is a net of springs: more springs per volume, stiffer net",
        ),
        _ => return None,
    })
}
