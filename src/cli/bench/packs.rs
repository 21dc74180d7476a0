//! The DEM bench packs of `assets/bench/` (the size and sample rows of `cempack bench`).

/// Packs of the size and sample rows, in `bench/` of an asset directory
/// ([`crate::assets::asset_dirs`]): DEM protocol D, 100 kPa, seed s, N grains.
pub fn bench_pack_file(n: usize, seed: u64) -> String {
    format!("d{n}_s{seed}.cpk")
}

/// First existing path of a bench pack along the asset directories.
pub fn bench_pack_path(n: usize, seed: u64) -> Option<std::path::PathBuf> {
    crate::assets::asset_dirs()
        .into_iter()
        .map(|d| d.join("bench").join(bench_pack_file(n, seed)))
        .find(|p| p.is_file())
}
