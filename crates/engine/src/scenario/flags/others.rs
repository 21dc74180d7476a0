//! The scenario flags that are not catalogue parameters: the source, the morphology
//! switches, the bond model and the reference switches, with their help lines.

use super::FlagKind;
use crate::scenario::Scenario;

/// A scenario flag that is not a catalogue parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Other {
    /// The flag without its dashes (`rigid-punch`); the Python keyword is `rigid_punch`.
    pub name: &'static str,
    pub kind: FlagKind,
    /// Its help line (the command line's `--help` shows it).
    pub about: &'static str,
    /// The reference it switches on, if it is one of [`References`](crate::scenario::References).
    pub(super) reference: Option<Reference>,
}

/// A reference switch of [`crate::scenario::References`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reference {
    Rigid,
    RigidPunch,
    SaturationUnion,
    C0Sensitivity,
    /// Skip the uncemented reference (on = `uncemented` off).
    NoUncemented,
}

impl Reference {
    /// Set the switch in `s`.
    pub(super) fn set(self, s: &mut Scenario, on: bool) {
        let r = &mut s.references;
        match self {
            Reference::Rigid => r.rigid = on,
            Reference::RigidPunch => r.rigid_punch = on,
            Reference::SaturationUnion => r.saturation_union = on,
            Reference::C0Sensitivity => r.c0_sensitivity = on,
            Reference::NoUncemented => r.uncemented = !on,
        }
    }

    /// The switch in `s`.
    pub(super) fn get(self, s: &Scenario) -> bool {
        let r = &s.references;
        match self {
            Reference::Rigid => r.rigid,
            Reference::RigidPunch => r.rigid_punch,
            Reference::SaturationUnion => r.saturation_union,
            Reference::C0Sensitivity => r.c0_sensitivity,
            Reference::NoUncemented => !r.uncemented,
        }
    }

    /// Its flag name.
    pub fn name(self) -> &'static str {
        OTHERS
            .iter()
            .find(|o| o.reference == Some(self))
            .map_or("", |o| o.name)
    }
}

const fn other(name: &'static str, kind: FlagKind, about: &'static str) -> Other {
    Other {
        name,
        kind,
        about,
        reference: None,
    }
}

const fn reference(name: &'static str, r: Reference, about: &'static str) -> Other {
    Other {
        name,
        kind: FlagKind::Switch,
        about,
        reference: Some(r),
    }
}

use FlagKind::{Path, Switch, Whole, Word};

/// The scenario flags that are not catalogue parameters.
pub static OTHERS: &[Other] = &[
    other(
        "preset",
        Path,
        "Start from this preset (RON); flags override its fields",
    ),
    other(
        "sample",
        Whole,
        "Sample of the state or of the --pack set, 0-based (default: 0; one sample is the \
         default of every command)",
    ),
    other(
        "samples",
        Word,
        "`--samples all`: every sample of the state or of the --pack set (means and \
         standard deviations); without it one sample (--sample)",
    ),
    other(
        "pack",
        Path,
        "A pack file: native .cpk or LAMMPS text dump. Its grain material (the file's \
         metadata) is used; --grain-e/--grain-nu that differ from it are refused. Repeat it \
         (--pack a.cpk --pack b.cpk …, or --pack a.cpk b.cpk … as a shell glob expands), or \
         give a folder (its .cpk and .dump files) or a quoted pattern ('dir/*.cpk', the \
         files it matches), all in name order, for a sample set of your own: sample k is \
         the k-th file, --samples all the mean ± standard deviation over them; the packs \
         must share grain, radius, protocol and pressure (within 5 %)",
    ),
    other(
        "bridging",
        Switch,
        "Bridging cementation with bond radius α = a/R and range h0 (in d)",
    ),
    other("coating", Switch, "Grain coating of thickness Δ"),
    other("model", Word, "Bond stiffness model"),
    reference(
        "rigid",
        Reference::Rigid,
        "Also compute the stiff-cement reference of Fig. 14 (the same bond model with \
         G_c = G_g, ν_c = 0.125): keys bulk_stiff_cement_pa, shear_stiff_cement_pa",
    ),
    reference(
        "rigid-punch",
        Reference::RigidPunch,
        "Also compute the rigid-punch reference (eqs. 7, 11): keys bulk_rigid_punch_pa, \
         shear_rigid_punch_pa (and their deprecated aliases bulk_rigid_pa, shear_rigid_pa)",
    ),
    reference(
        "saturation-union",
        Reference::SaturationUnion,
        "Also compute the union saturation (overlapping bridges counted once): keys \
         saturation_union, saturation_union_error",
    ),
    reference(
        "c0-sensitivity",
        Reference::C0Sensitivity,
        "Also compute the c0 sensitivity K1/K0c, G1/G0c",
    ),
    reference(
        "no-uncemented",
        Reference::NoUncemented,
        "Skip the uncemented reference",
    ),
];
