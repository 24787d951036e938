//! Names that come from what the user wrote and end up in files or pages: one rule for each, applied at
//! validate time (for a located error) and again where the name is used (so no written path can leave the
//! report folder, whatever reaches it). An id names a file only through [`file_stem`].

/// Characters a reader does not see but that change what text shows or means: C0/C1 controls (NUL among
/// them), and the invisible format characters of Unicode (bidirectional overrides and isolates, the
/// zero-width ones, the byte-order mark) that "Trojan Source" text uses.
pub fn is_hidden(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{061C}' | '\u{180E}' | '\u{200B}'..='\u{200F}' | '\u{202A}'..='\u{202E}' | '\u{2060}'..='\u{2069}' | '\u{FEFF}')
}

/// Why an id is not fit to name anything (shown in an HTML page, used as a key): it holds a hidden
/// character ([`is_hidden`]); `None` when it is fit.
pub fn id_problem(id: &str) -> Option<String> {
    if id.trim().is_empty() {
        return Some("the id is empty".into());
    }
    id.chars().find(|&c| is_hidden(c)).map(|c| format!("the id holds the invisible character U+{:04X}", c as u32))
}

/// Longest file stem taken from an id, in bytes (file systems allow 255 for the whole name).
pub const MAX_STEM_BYTES: usize = 100;

/// The file stem an id gives (the id itself), or why it cannot name a file: the stem must be one plain
/// name inside its folder on every common file system — no `/` or `\`, none of `<>:"|?*`, no hidden
/// character, not starting with `.` (so neither `.` nor `..` nor a hidden file), not ending in a space or
/// `.`, not a device name of Windows (`CON`, `NUL`, `COM1`, …), at most [`MAX_STEM_BYTES`] bytes.
pub fn file_stem(id: &str) -> std::result::Result<&str, String> {
    if let Some(p) = id_problem(id) {
        return Err(p);
    }
    if let Some(c) = id.chars().find(|c| matches!(c, '/' | '\\' | '<' | '>' | ':' | '"' | '|' | '?' | '*')) {
        return Err(format!("`{c}` cannot be part of a file name"));
    }
    if id.starts_with('.') {
        return Err("a file name from an id cannot start with `.`".into());
    }
    if id.ends_with(['.', ' ']) {
        return Err("a file name from an id cannot end with `.` or a space".into());
    }
    if id.len() > MAX_STEM_BYTES {
        return Err(format!("the id has {} bytes; a file name from an id has at most {MAX_STEM_BYTES}", id.len()));
    }
    let base = id.split('.').next().unwrap_or(id).to_ascii_uppercase();
    let device = matches!(base.as_str(), "CON" | "PRN" | "AUX" | "NUL")
        || (base.len() == 4
            && (base.starts_with("COM") || base.starts_with("LPT"))
            && base.as_bytes()[3].is_ascii_digit());
    if device {
        return Err(format!("`{id}` is a device name on Windows"));
    }
    Ok(id)
}

/// Whether a relative path (of a file inside a report folder) stays inside that folder: every component
/// a plain name that [`file_stem`] would accept with its extension (no root, no `.` or `..`, no prefix).
pub fn is_confined(rel: &str) -> bool {
    let p = std::path::Path::new(rel);
    !rel.is_empty()
        && !rel.contains('\\')
        && p.components().all(|c| match c {
            std::path::Component::Normal(n) => n.to_str().is_some_and(|n| file_stem(n).is_ok()),
            _ => false,
        })
}

/// `s` with every hidden character ([`is_hidden`]) but tab, line feed and carriage return shown as
/// `⟨U+XXXX⟩`, for a page that shows text the user wrote (so what is shown is what is there).
pub fn visible(s: &str) -> std::borrow::Cow<'_, str> {
    let shown = |c: char| !is_hidden(c) || matches!(c, '\t' | '\n' | '\r');
    if s.chars().all(shown) {
        return std::borrow::Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 16);
    for c in s.chars() {
        if shown(c) {
            out.push(c);
        } else {
            out.push_str(&format!("⟨U+{:04X}⟩", c as u32));
        }
    }
    std::borrow::Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_that_leave_the_folder_or_hide_text_are_refused() {
        for bad in [
            "../../victim/keep",
            "a/b",
            "a\\b",
            "..",
            ".",
            ".hidden",
            "nul\0byte",
            "bidi\u{202E}txt",
            "zero\u{200B}width",
            "",
            "  ",
            "CON",
            "com1.txt",
            "trailing.",
            "colon:",
        ] {
            assert!(file_stem(bad).is_err(), "{bad:?} accepted");
        }
        for good in ["run-up", "rig_1", "ü-Messung", "a b", "test.2024", "console"] {
            assert_eq!(file_stem(good), Ok(good));
        }
        assert!(file_stem(&"x".repeat(MAX_STEM_BYTES + 1)).is_err());
    }

    #[test]
    fn confined_paths_have_only_plain_components() {
        assert!(is_confined("recordings/run-up.csv"));
        assert!(is_confined("figures/modes/figure-1-1.svg"));
        for bad in ["../x.csv", "recordings/../../x", "/etc/passwd", "recordings/.x", "a\\b", ""] {
            assert!(!is_confined(bad), "{bad:?}");
        }
    }

    #[test]
    fn hidden_characters_are_shown_as_code_points() {
        assert_eq!(visible("a\u{202E}b\0c\td"), "a⟨U+202E⟩b⟨U+0000⟩c\td");
        assert!(matches!(visible("plain µ text"), std::borrow::Cow::Borrowed(_)));
    }
}
