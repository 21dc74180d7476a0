//! The application under abuse: random use on the test backend with the real engine, kills
//! of the real binary during its writes, and (ignored, under tmux) a soak of the real
//! binary and its memory over long use:
//! `cargo test --test abuse -- --ignored --test-threads 1`.

#[path = "../common/busy.rs"]
mod busy;
mod harness;
mod kill_last;
mod kill_safety;
mod memory;
mod prop_actions;
mod soak;
mod tmux;
#[path = "../common/tmux.rs"]
mod tmux_check;
