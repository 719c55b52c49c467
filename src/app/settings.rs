//! What the window remembers between runs: the user's own settings (today whether the
//! single-key shortcuts act), in `settings.toml` under the user's configuration folder. A
//! file that cannot be read is said in one line and the defaults used; nothing else.

use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The remembered settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct Settings {
    pub single_key_shortcuts: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            single_key_shortcuts: true,
        }
    }
}

/// Where they live: `$EULERLAB_CONFIG_DIR`, else `$XDG_CONFIG_HOME/eulerlab`, else
/// `~/.config/eulerlab`; none without a home.
pub fn path() -> Option<PathBuf> {
    path_from(|name| std::env::var_os(name))
}

/// The same, with the environment read through `env`.
fn path_from(env: impl Fn(&str) -> Option<std::ffi::OsString>) -> Option<PathBuf> {
    let var = |name| env(name).filter(|v| !v.is_empty()).map(PathBuf::from);
    let folder = var("EULERLAB_CONFIG_DIR")
        .or_else(|| var("XDG_CONFIG_HOME").map(|d| d.join("eulerlab")))
        .or_else(|| var("HOME").map(|h| h.join(".config/eulerlab")))?;
    Some(folder.join("settings.toml"))
}

impl Settings {
    /// The settings at `path()`: the defaults where there is no file; the defaults and one
    /// line saying why where there is one that cannot be read.
    pub fn load() -> (Settings, Option<String>) {
        match path() {
            Some(path) => Settings::load_from(&path),
            None => (Settings::default(), None),
        }
    }

    fn load_from(path: &std::path::Path) -> (Settings, Option<String>) {
        match std::fs::read_to_string(path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => (Settings::default(), None),
            Err(e) => (Settings::default(), Some(unreadable(path, &e.to_string()))),
            Ok(text) => match toml::from_str(&text) {
                Ok(settings) => (settings, None),
                Err(e) => (Settings::default(), Some(unreadable(path, e.message()))),
            },
        }
    }

    /// Writes them (whole, or not at all); a failure is said, not fatal.
    pub fn save(&self) -> Result<(), String> {
        let path = path().ok_or("no home folder to keep settings in")?;
        if let Some(folder) = path.parent() {
            std::fs::create_dir_all(folder).map_err(|e| e.to_string())?;
        }
        let text = toml::to_string(self).expect("plain settings serialise");
        crate::export::atomic::write_atomically(&path, text.as_bytes()).map_err(|e| e.to_string())
    }
}

fn unreadable(path: &std::path::Path, why: &str) -> String {
    format!(
        "{}: {}; the window uses its defaults",
        crate::shown::shown_path(path),
        crate::shown::cut_to(why.lines().next().unwrap_or(why), 120)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_read_back_and_a_bad_file_is_one_line() {
        let s = Settings {
            single_key_shortcuts: false,
        };
        let text = toml::to_string(&s).unwrap();
        assert_eq!(text.trim(), "single-key-shortcuts = false");
        assert_eq!(toml::from_str::<Settings>(&text).unwrap(), s);
        let e = toml::from_str::<Settings>("single-key-shortcuts = 3").unwrap_err();
        let line = unreadable(std::path::Path::new("/x/settings.toml"), e.message());
        assert!(
            !line.contains('\n') && line.contains("settings.toml"),
            "{line}"
        );
        assert!(
            toml::from_str::<Settings>("colour = 1").is_err(),
            "unknown keys are refused"
        );
        // From a folder: absent is the defaults, unreadable is the defaults and one line.
        let dir = std::env::temp_dir().join(format!("eulerlab-settings-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("settings.toml");
        assert_eq!(Settings::load_from(&file), (Settings::default(), None));
        std::fs::write(&file, "single-key-shortcuts = false\n").unwrap();
        assert_eq!(Settings::load_from(&file), (s, None));
        std::fs::write(&file, "single-key-shortcuts = maybe\n").unwrap();
        let (settings, why) = Settings::load_from(&file);
        assert_eq!(settings, Settings::default());
        assert!(why.is_some_and(|w| !w.contains('\n')));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_folder_is_eulerlab_s_own_then_xdg_s_then_home_s() {
        use std::ffi::OsString;
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |name: &str| {
                pairs
                    .iter()
                    .find(|(k, _)| *k == name)
                    .map(|(_, v)| OsString::from(v))
            }
        };
        let at = |p: Option<PathBuf>| p.map(|p| p.display().to_string());
        assert_eq!(
            at(path_from(env(&[
                ("EULERLAB_CONFIG_DIR", "/e"),
                ("HOME", "/h")
            ])))
            .as_deref(),
            Some("/e/settings.toml")
        );
        assert_eq!(
            at(path_from(env(&[("XDG_CONFIG_HOME", "/x"), ("HOME", "/h")]))).as_deref(),
            Some("/x/eulerlab/settings.toml")
        );
        assert_eq!(
            at(path_from(env(&[("HOME", "/h")]))).as_deref(),
            Some("/h/.config/eulerlab/settings.toml")
        );
        assert_eq!(path_from(env(&[])), None);
    }
}
