//! What a command does differently where the viewer runs, said beside
//! its key in the panel and the key help: the documented stand-in for
//! what the context lacks (WebGL2 has no tessellation shaders and no
//! `glPolygonMode`) or what a front door cannot do (a page cannot close
//! its tab). A command that is unavailable is refused with a message,
//! never dropped without a word.

use std::collections::HashMap;

use lueur_core::commands::{KEY_TABLE, key_of};
use lueur_core::{Command, InputEvent};
use lueur_gl::DriverLimits;

/// Why F9 does nothing without a course shader folder.
pub const COMPARE_NEEDS_COURSE: &str = "compares a course shader folder with lueur's reference: start the viewer with --course-shaders DIR";

/// A note on one command.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyNote {
    /// What the user should know.
    pub text: String,
    /// The command does nothing here: pressing it says so instead.
    pub unavailable: bool,
}

/// The notes of every command that has one.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct KeyNotes {
    notes: HashMap<Command, KeyNote>,
}

impl KeyNotes {
    /// The notes that follow from what the context lacks, and F9's,
    /// which needs a course folder (removed when one is in use).
    pub fn for_limits(limits: &DriverLimits) -> Self {
        let mut notes = Self::default();
        notes.unavailable(Command::CycleCompare, COMPARE_NEEDS_COURSE);
        if !limits.tessellation {
            notes.substitute(
                Command::ToggleTessellation,
                "no tessellation shaders here: the patch is subdivided on the CPU at the same levels and lifted in the vertex shader",
            );
            notes.unavailable(
                Command::ToggleTerrainMesh,
                "no tessellation shaders here: the terrain is always the CPU grid",
            );
        }
        if !limits.polygon_mode {
            notes.substitute(
                Command::ToggleWireframe,
                "no glPolygonMode here: the wireframe is drawn from line primitives, the triangles' edges",
            );
        }
        notes
    }

    /// Notes that `command` works, differently: `text` says how.
    pub fn substitute(&mut self, command: Command, text: &str) {
        self.set(command, text, false);
    }

    /// Notes that `command` does nothing here: `text` says why.
    pub fn unavailable(&mut self, command: Command, text: &str) {
        self.set(command, text, true);
    }

    fn set(&mut self, command: Command, text: &str, unavailable: bool) {
        self.notes.insert(
            command,
            KeyNote {
                text: text.to_string(),
                unavailable,
            },
        );
    }

    /// Forgets the note of `command`: it works as everywhere again.
    pub fn remove(&mut self, command: Command) {
        self.notes.remove(&command);
    }

    /// `key: text` for each command unavailable here, in the key table's
    /// order.
    pub fn unavailable_lines(&self) -> Vec<String> {
        KEY_TABLE
            .iter()
            .filter_map(|b| {
                let note = self.get(b.command).filter(|n| n.unavailable)?;
                Some(format!("{}: {}", b.key, note.text))
            })
            .collect()
    }

    /// The note of `command`, if it has one.
    pub fn get(&self, command: Command) -> Option<&KeyNote> {
        self.notes.get(&command)
    }

    /// The message that refuses `event`, when it is a command that is
    /// unavailable here.
    pub fn refusal(&self, event: &InputEvent) -> Option<String> {
        let InputEvent::Command(command) = event else {
            return None;
        };
        let note = self.get(*command).filter(|n| n.unavailable)?;
        let key = key_of(*command).unwrap_or("this key");
        Some(format!("{key}: {}", note.text))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unavailable_commands_are_refused_with_their_key_and_reason() {
        let mut n = KeyNotes::default();
        n.unavailable(Command::Quit, "a page cannot close its tab");
        n.substitute(Command::ReloadShaders, "fetched from the server");
        assert_eq!(
            n.refusal(&InputEvent::Command(Command::Quit)).as_deref(),
            Some("q: a page cannot close its tab")
        );
        assert_eq!(
            n.refusal(&InputEvent::Command(Command::ReloadShaders)),
            None
        );
        assert_eq!(n.refusal(&InputEvent::Wheel(1.0)), None);
        assert!(
            n.get(Command::ReloadShaders)
                .is_some_and(|k| !k.unavailable)
        );
        assert!(n.get(Command::ToggleAxes).is_none());
        // Every key of the command is listed.
        assert_eq!(
            n.unavailable_lines(),
            [
                "q: a page cannot close its tab",
                "escape: a page cannot close its tab"
            ]
        );
        n.remove(Command::Quit);
        assert_eq!(n.refusal(&InputEvent::Command(Command::Quit)), None);
        assert!(n.unavailable_lines().is_empty());
    }
}
