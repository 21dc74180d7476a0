//! The terminal the application draws on: raw mode, the alternate screen and mouse
//! capture ([`init`]), undone on every exit path ([`restore`], also from the panic hook of
//! [`install_panic_hook`]).

use crate::Result;
use crate::tui::worker::WORKER_THREAD;
use std::io::stdout;

/// Enter raw mode, the alternate screen and mouse capture; on failure undo what was done.
pub fn init() -> Result<ratatui::DefaultTerminal> {
    let io = |e: std::io::Error| crate::Error::io("terminal", e);
    ratatui::crossterm::terminal::enable_raw_mode().map_err(io)?;
    if let Err(e) = ratatui::crossterm::execute!(
        stdout(),
        ratatui::crossterm::terminal::EnterAlternateScreen,
        ratatui::crossterm::event::EnableMouseCapture
    ) {
        restore();
        return Err(io(e));
    }
    ratatui::Terminal::new(ratatui::backend::CrosstermBackend::new(stdout())).map_err(|e| {
        restore();
        io(e)
    })
}

/// Undo everything [`init`] did (mouse capture included, which ratatui's restore
/// does not undo); safe to call more than once. The panic hook calls it too.
pub fn restore() {
    let _ = ratatui::crossterm::execute!(
        stdout(),
        ratatui::crossterm::event::DisableMouseCapture,
        ratatui::crossterm::cursor::Show
    );
    ratatui::restore();
}

/// Restore the terminal before the default panic message, except for panics on the
/// worker thread, which the worker catches and reports in the UI.
pub fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if std::thread::current().name() == Some(WORKER_THREAD) {
            return;
        }
        restore();
        previous(info);
    }));
}
