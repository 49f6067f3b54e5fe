//! Where a run's case came from: the case file, a hash of its bytes and every `--set` in
//! the order given — recorded in every report (`"provenance"` in the JSON), shown in
//! titles ("baseline (modified: aerostat.fins.area = 20)") and used for the default
//! output folder, so that a modified case never overwrites or passes for the unmodified
//! one.
//!
//! Contract:
//! - `case_file` is the path as given on the command line; `case_fnv1a64` is the 64-bit
//!   FNV-1a hash of the file's bytes as 16 lowercase hex digits (an identity check of the
//!   input, not a cryptographic one). Both are null for a case built in memory.
//! - `overrides` are `{ "key", "value" }` with the text on either side of the first `=`,
//!   trimmed (exactly what was applied, see [`super::overrides`]), in command-line order.
//! - [`Provenance::folder_name`] is deterministic: the case name, then `+key=value` per
//!   override, with every character outside `A-Z a-z 0-9 . _ + = -` replaced by `_`; when
//!   that replacement changed the text, `-` + 8 hex digits of the FNV-1a hash of the exact
//!   text are appended (so `description=a/b` and `description=a_b` never share a folder);
//!   a name longer than [`MAX_FOLDER_NAME`] bytes is cut and ends in `-` + the hash of the
//!   full name, so two different override lists never share a folder by truncation.

use serde::{Deserialize, Serialize};

/// Longest default folder name [bytes] (file systems allow 255).
pub const MAX_FOLDER_NAME: usize = 120;

/// One `--set key=value`, as applied.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Override {
    pub key: String,
    pub value: String,
}

impl Override {
    /// Split a `key=value` argument as [`super::overrides::parse_assignment`] does (only
    /// called on arguments that were applied, so the `=` is there).
    pub fn from_argument(argument: &str) -> Self {
        let (key, value) = argument.split_once('=').unwrap_or((argument, ""));
        Self {
            key: key.trim().to_string(),
            value: value.trim().to_string(),
        }
    }
}

/// The origin of one configuration's case.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Provenance {
    /// The case file as given; null for a case built in memory.
    pub case_file: Option<String>,
    /// FNV-1a (64-bit) of the file's bytes, 16 hex digits; null for a case built in memory.
    pub case_fnv1a64: Option<String>,
    /// Every `--set`, in order.
    pub overrides: Vec<Override>,
}

/// 64-bit FNV-1a of `bytes`.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

impl Provenance {
    /// A case read from `path` (its bytes `bytes`) with `overrides` applied in order.
    pub fn from_file(path: &std::path::Path, bytes: &[u8], overrides: &[String]) -> Self {
        Self {
            case_file: Some(path.display().to_string()),
            case_fnv1a64: Some(format!("{:016x}", fnv1a64(bytes))),
            overrides: overrides.iter().map(|a| Override::from_argument(a)).collect(),
        }
    }

    /// A case built in memory (library use, tests): no file, no overrides.
    pub fn in_memory() -> Self {
        Self {
            case_file: None,
            case_fnv1a64: None,
            overrides: vec![],
        }
    }

    /// Whether any `--set` changed the case.
    pub fn is_modified(&self) -> bool {
        !self.overrides.is_empty()
    }

    /// `name`, or `name (modified: k = v, k2 = v2)`.
    pub fn title(&self, name: &str) -> String {
        if self.overrides.is_empty() {
            return name.to_string();
        }
        let sets: Vec<String> = self
            .overrides
            .iter()
            .map(|o| format!("{} = {}", o.key, o.value))
            .collect();
        format!("{name} (modified: {})", sets.join(", "))
    }

    /// The default report folder's name: `name` unmodified, else `name+k=v+k2=v2`,
    /// sanitized and bounded (module doc).
    pub fn folder_name(&self, name: &str) -> String {
        let mut full = name.to_string();
        for o in &self.overrides {
            full.push_str(&format!("+{}={}", o.key, o.value));
        }
        safe_folder_name(&full)
    }
}

/// `text` as a file name: characters outside `A-Z a-z 0-9 . _ + = -` become `_`, a leading
/// `.` becomes `_`, and if that changed anything, `-` + the low 32 bits of the FNV-1a hash
/// of `text` (8 hex digits) is appended; longer than [`MAX_FOLDER_NAME`] bytes, it is cut and suffixed with
/// `-` and the FNV-1a hash of the whole text.
pub fn safe_folder_name(text: &str) -> String {
    let mut s: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._+=-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.starts_with('.') {
        s.replace_range(0..1, "_");
    }
    if s != text {
        s.push_str(&format!("-{:08x}", fnv1a64(text.as_bytes()) & 0xffff_ffff));
    }
    if s.len() > MAX_FOLDER_NAME {
        // Every character is ASCII here, so any byte index is a boundary.
        s.truncate(MAX_FOLDER_NAME - 17);
        s.push_str(&format!("-{:016x}", fnv1a64(text.as_bytes())));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_matches_the_published_vectors() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn titles_and_folders_name_the_overrides() {
        let p = Provenance::from_file(
            std::path::Path::new("cases/baseline.json"),
            b"{}",
            &["aerostat.fins.area = 20".into(), "tether.length=100".into()],
        );
        assert_eq!(
            p.title("baseline"),
            "baseline (modified: aerostat.fins.area = 20, tether.length = 100)"
        );
        assert_eq!(
            p.folder_name("baseline"),
            "baseline+aerostat.fins.area=20+tether.length=100"
        );
        assert_eq!(Provenance::in_memory().title("baseline"), "baseline");
        assert_eq!(Provenance::in_memory().folder_name("baseline"), "baseline");
    }

    #[test]
    fn folder_names_are_safe_and_bounded() {
        let odd = safe_folder_name("a b/../c\u{e9}");
        assert!(
            odd.starts_with("a_b_.._c_-") && odd.len() == "a_b_.._c_-".len() + 8,
            "{odd}"
        );
        assert!(safe_folder_name(".x").starts_with("_x-"));
        assert_eq!(safe_folder_name("b+k=1.5_x-y"), "b+k=1.5_x-y");
        let long_a = safe_folder_name(&format!("b+k={}", "1".repeat(300)));
        let long_b = safe_folder_name(&format!("b+k={}2", "1".repeat(300)));
        assert_eq!(long_a.len(), MAX_FOLDER_NAME);
        assert_ne!(long_a, long_b);
    }

    #[test]
    fn overrides_that_sanitize_alike_get_distinct_folders() {
        let folder = |set: &str| {
            Provenance::from_file(std::path::Path::new("c.json"), b"{}", &[set.into()]).folder_name("baseline")
        };
        let slash = folder("description=a/b");
        let under = folder("description=a_b");
        assert_eq!(under, "baseline+description=a_b");
        assert!(slash.starts_with("baseline+description=a_b-"), "{slash}");
        assert_ne!(slash, under);
        assert_ne!(slash, folder("description=a b"));
    }
}
