//! The screen's styles, with colour only when allowed (the `NO_COLOR` convention): the
//! selection is always reverse + bold, so that it shows without colour too.

use ratatui::style::{Color, Modifier, Style};

/// Styles, with colour only when allowed (NO_COLOR): selection is always reverse + bold.
#[derive(Clone, Copy, Debug)]
pub struct Theme {
    pub colour: bool,
}

impl Theme {
    fn fg(self, c: Color) -> Style {
        if self.colour {
            Style::new().fg(c)
        } else {
            Style::new()
        }
    }
    /// The selected row or tab.
    pub fn selected(self) -> Style {
        Style::new().add_modifier(Modifier::REVERSED | Modifier::BOLD)
    }
    /// Titles and labels worth seeing first.
    pub fn accent(self) -> Style {
        self.fg(Color::Cyan).add_modifier(Modifier::BOLD)
    }
    /// Secondary or stale text.
    pub fn dim(self) -> Style {
        if self.colour {
            Style::new().fg(Color::DarkGray)
        } else {
            Style::new().add_modifier(Modifier::DIM)
        }
    }
    /// Errors.
    pub fn error(self) -> Style {
        self.fg(Color::Red).add_modifier(Modifier::BOLD)
    }
    /// Final numbers.
    pub fn good(self) -> Style {
        self.fg(Color::Green)
    }
    /// Bulk modulus series.
    pub fn bulk(self) -> Style {
        self.fg(Color::Yellow)
    }
    /// Shear modulus series.
    pub fn shear(self) -> Style {
        self.fg(Color::Magenta)
    }
}
