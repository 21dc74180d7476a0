//! The worker's engine for a run of the application, and the test-only fault injection
//! of the end-to-end tests.

use crate::Result;
use crate::scenario::Scenario;

/// Test-only fault injection (end-to-end tests): `CEMPACK_TEST_PANIC=worker` makes the
/// engine panic inside the worker on every evaluation; `=ui` makes the UI thread panic
/// on the first key press. Read in debug builds only ([`test_panic`]); release builds
/// ignore the variable.
pub const TEST_PANIC: &str = "CEMPACK_TEST_PANIC";

/// Whether the test-only panic hook asks for `what` (always false in release builds).
pub fn test_panic(what: &str) -> bool {
    cfg!(debug_assertions) && std::env::var(TEST_PANIC).as_deref() == Ok(what)
}

struct PanickingEngine;

impl crate::tui::worker::compute::Compute for PanickingEngine {
    fn evaluate(
        &mut self,
        _: &Scenario,
        _: crate::tui::worker::compute::Level,
        _: &std::sync::atomic::AtomicBool,
    ) -> Result<crate::tui::worker::compute::Outcome> {
        panic!("injected by {TEST_PANIC}=worker");
    }
}

pub fn engine_for_run() -> Box<dyn crate::tui::worker::compute::Compute> {
    if test_panic("worker") {
        Box::new(PanickingEngine)
    } else {
        Box::new(crate::tui::worker::engine::EngineCompute::new())
    }
}
