//! The one keymap table: key → action → description. The key handler, the footer hints
//! and the `?` help overlay are all generated from [`BINDINGS`], so they cannot drift.

use crate::tui::state::action::{Action, Step};
use ratatui::crossterm::event::{Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

mod bindings;

pub use bindings::BINDINGS;

use Context::*;
use Key::AnyChar;

/// Where a binding applies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Context {
    /// The main screen.
    Main,
    /// A text prompt (typed value, preset name).
    Prompt,
    /// The preset list.
    List,
    /// A yes / no question (replace a preset).
    Confirm,
    /// A lesson and the list of lessons.
    Lesson,
    /// The `?` help overlay.
    Help,
    /// Everywhere (also over the help overlay).
    Global,
}

/// A key as written in the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A key without Ctrl.
    Code(KeyCode),
    /// Ctrl + character.
    Ctrl(char),
    /// Any printable character (prompts).
    AnyChar,
}

/// The action a binding produces (actions without data only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    Quit,
    QuitAsk,
    ToggleHelp,
    Glossary,
    ToggleExplain,
    SelectPrev,
    SelectNext,
    Adjust(Step),
    ToggleMorphology,
    NextPicture,
    PrevPicture,
    BeginEdit,
    SavePrompt,
    OpenPrompt,
    PackPrompt,
    Recompute,
    FocusResults,
    Pin,
    Unpin,
    CycleCurveY,
    CycleCurveX,
    ToggleFullPicture,
    Char,
    Backspace,
    Confirm,
    Cancel,
    Yes,
    No,
    OpenLessons,
    LessonNext,
    LessonPrev,
    Export,
    CopyResults,
    /// Scroll the help overlay: a line (`Fine`) or a column (`Coarse`).
    Scroll(Step),
}

/// One row of the keymap.
#[derive(Clone, Copy, Debug)]
pub struct Binding {
    pub context: Context,
    pub keys: &'static [Key],
    pub action: Bound,
    /// Description for the help overlay.
    pub help: &'static str,
    /// Short hint for the footer, if the binding is shown there.
    pub footer: Option<&'static str>,
}

impl Bound {
    /// The [`Action`] this binding produces; `c` is the typed character for [`Bound::Char`].
    pub fn to_action(self, c: char) -> Action {
        match self {
            Bound::Quit => Action::Quit,
            Bound::QuitAsk => Action::QuitAsk,
            Bound::ToggleHelp => Action::ToggleHelp,
            Bound::Glossary => Action::Glossary,
            Bound::ToggleExplain => Action::ToggleExplain,
            Bound::SelectPrev => Action::SelectPrev,
            Bound::SelectNext => Action::SelectNext,
            Bound::Adjust(s) => Action::Adjust(s),
            Bound::ToggleMorphology => Action::ToggleMorphology,
            Bound::NextPicture => Action::NextPicture,
            Bound::PrevPicture => Action::PrevPicture,
            Bound::BeginEdit => Action::BeginEdit,
            Bound::SavePrompt => Action::SavePrompt,
            Bound::OpenPrompt => Action::OpenPrompt,
            Bound::PackPrompt => Action::PackPrompt,
            Bound::Recompute => Action::Recompute,
            Bound::FocusResults => Action::FocusResults,
            Bound::Pin => Action::Pin,
            Bound::Unpin => Action::Unpin,
            Bound::CycleCurveY => Action::CycleCurveY,
            Bound::CycleCurveX => Action::CycleCurveX,
            Bound::ToggleFullPicture => Action::ToggleFullPicture,
            Bound::Char => Action::Char(c),
            Bound::Backspace => Action::Backspace,
            Bound::Confirm => Action::Confirm,
            Bound::Cancel => Action::Cancel,
            Bound::Yes => Action::Yes,
            Bound::No => Action::No,
            Bound::OpenLessons => Action::OpenLessons,
            Bound::LessonNext => Action::LessonNext,
            Bound::LessonPrev => Action::LessonPrev,
            Bound::Export => Action::Export,
            Bound::CopyResults => Action::CopyResults,
            Bound::Scroll(s) => Action::Scroll(s),
        }
    }
}

impl Key {
    fn matches(self, ev: &KeyEvent) -> bool {
        let ctrl = ev.modifiers.contains(KeyModifiers::CONTROL);
        match self {
            Key::Ctrl(c) => ctrl && ev.code == KeyCode::Char(c),
            Key::Code(code) => !ctrl && ev.code == code,
            Key::AnyChar => !ctrl && matches!(ev.code, KeyCode::Char(_)),
        }
    }

    /// How the key is written in the help and the footer.
    pub fn label(self) -> String {
        match self {
            Key::Ctrl(c) => format!("Ctrl-{}", c.to_ascii_uppercase()),
            Key::AnyChar => "text".into(),
            Key::Code(code) => match code {
                KeyCode::Up => "↑".into(),
                KeyCode::Down => "↓".into(),
                KeyCode::Left => "←".into(),
                KeyCode::Right => "→".into(),
                KeyCode::PageUp => "PgUp".into(),
                KeyCode::PageDown => "PgDn".into(),
                KeyCode::Home => "Home".into(),
                KeyCode::End => "End".into(),
                KeyCode::Enter => "Enter".into(),
                KeyCode::Esc => "Esc".into(),
                KeyCode::Tab => "Tab".into(),
                KeyCode::BackTab => "S-Tab".into(),
                KeyCode::Backspace => "Bksp".into(),
                KeyCode::Char(c) => c.to_string(),
                other => format!("{other:?}"),
            },
        }
    }
}

impl Binding {
    /// All keys of the binding, e.g. `↑/k`.
    pub fn keys_label(&self) -> String {
        self.keys
            .iter()
            .map(|k| k.label())
            .collect::<Vec<_>>()
            .join("/")
    }
}

/// The action for key event `ev` in `context`, or `None` if unbound. Only key presses
/// count (Windows also reports releases).
pub fn action_for(context: Context, ev: &KeyEvent) -> Option<Action> {
    if ev.kind != KeyEventKind::Press {
        return None;
    }
    let c = match ev.code {
        KeyCode::Char(c) => c,
        _ => '\0',
    };
    // Exact keys first, then the catch-all text binding of prompts.
    let exact = BINDINGS.iter().find(|bd| {
        (bd.context == context || bd.context == Global)
            && bd.keys.iter().any(|k| *k != AnyChar && k.matches(ev))
    });
    let found = exact.or_else(|| {
        BINDINGS
            .iter()
            .find(|bd| bd.context == context && bd.keys.contains(&AnyChar) && AnyChar.matches(ev))
    });
    found.map(|bd| bd.action.to_action(c))
}

/// The keys one terminal event stands for. A terminal sends Esc as one byte and the next
/// key right after it; when both land in one read, crossterm reports them as a single
/// Alt+key event (`Esc v` reads as Alt-v), so a quick `Esc` then `v` would lose the Esc.
/// No binding uses Alt, so such an event is taken as the two keys typed: Esc, then the
/// key without Alt. Every other event is itself.
pub fn typed(ev: Event) -> Vec<Event> {
    match ev {
        Event::Key(k) if k.modifiers.contains(KeyModifiers::ALT) => {
            let esc = KeyEvent::new_with_kind(KeyCode::Esc, KeyModifiers::NONE, k.kind);
            let key = KeyEvent {
                modifiers: k.modifiers - KeyModifiers::ALT,
                ..k
            };
            vec![Event::Key(esc), Event::Key(key)]
        }
        other => vec![other],
    }
}

/// Footer hints for `context`: (keys, hint) pairs in table order.
pub fn footer(context: Context) -> Vec<(String, &'static str)> {
    BINDINGS
        .iter()
        .filter(|bd| bd.context == context)
        .filter_map(|bd| bd.footer.map(|f| (footer_keys(bd), f)))
        .collect()
}

/// Footer key label: for arrow pairs show both directions (↑↓, ←→).
fn footer_keys(bd: &Binding) -> String {
    match bd.action {
        Bound::SelectNext | Bound::Scroll(Step::Fine(_)) => "↑↓".into(),
        Bound::Adjust(Step::Fine(_)) => "←→".into(),
        Bound::Adjust(Step::Coarse(_)) => "+-".into(),
        _ => bd.keys[0].label(),
    }
}

/// Name of a context in the help and the keys table.
pub fn context_name(c: Context) -> &'static str {
    match c {
        Context::Main => "main screen",
        Context::Prompt => "prompts",
        Context::List => "preset list",
        Context::Confirm => "questions",
        Context::Lesson => "lessons",
        Context::Help => "help overlay",
        Context::Global => "everywhere",
    }
}

/// What the mouse does on the main screen (see `crate::tui::update::mouse`): (gesture, effect).
pub const MOUSE: &[(&str, &str)] = &[
    (
        "click",
        "select a control; on a slider's bar, set its value",
    ),
    ("drag", "move the selected slider along its bar"),
    ("wheel", "adjust the selected control (fine step)"),
    ("click a tab", "show that picture"),
    ("click a result", "select it (then i explains it)"),
];

/// The contexts of the keys table, in its order.
const TABLE_CONTEXTS: [Context; 7] = [
    Context::Global,
    Context::Main,
    Context::Prompt,
    Context::List,
    Context::Confirm,
    Context::Lesson,
    Context::Help,
];

/// The whole keymap as a markdown table, two bindings to a row (where, then keys and
/// what they do twice): the README's keys table is generated from it, so that it cannot
/// drift from the bindings.
pub fn markdown_table() -> String {
    let mut out = String::from("| where | keys | does | keys | does |\n|---|---|---|---|---|\n");
    let cell = |keys: String, does: &str| format!("{keys} | {}", does.replace('|', "\\|"));
    for ctx in TABLE_CONTEXTS {
        let cells: Vec<String> = BINDINGS
            .iter()
            .filter(|b| b.context == ctx)
            .map(|bd| {
                let keys = bd
                    .keys
                    .iter()
                    .map(|k| format!("`{}`", k.label().replace('|', "\\|")))
                    .collect::<Vec<_>>()
                    .join(" ");
                cell(keys, bd.help)
            })
            .collect();
        push_pairs(&mut out, context_name(ctx), &cells);
    }
    let mouse: Vec<String> = MOUSE
        .iter()
        .map(|(gesture, does)| cell(gesture.to_string(), does))
        .collect();
    push_pairs(&mut out, "mouse", &mouse);
    out
}

/// Rows of the keys table: `where`, then the cells two by two.
fn push_pairs(out: &mut String, place: &str, cells: &[String]) {
    for pair in cells.chunks(2) {
        let second = pair.get(1).map_or(" | ", String::as_str);
        out.push_str(&format!("| {place} | {} | {second} |\n", pair[0]));
    }
}

/// Rows of [`markdown_table`] below its header: each context's bindings and the mouse's
/// gestures, two to a row.
pub fn markdown_rows() -> usize {
    TABLE_CONTEXTS
        .iter()
        .map(|c| {
            BINDINGS
                .iter()
                .filter(|b| b.context == *c)
                .count()
                .div_ceil(2)
        })
        .sum::<usize>()
        + MOUSE.len().div_ceil(2)
}
