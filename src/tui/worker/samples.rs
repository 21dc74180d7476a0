//! Which samples of the paper's states are shipped, for the samples control (the app
//! reads the assets only through the `tui::worker` files).

/// For each state 1–8 with shipped samples: (state, sample indices).
pub fn sample_sets() -> Vec<(u8, Vec<usize>)> {
    (1..=8)
        .map(|n| (n, crate::assets::available_samples(n)))
        .filter(|(_, v)| !v.is_empty())
        .collect()
}
