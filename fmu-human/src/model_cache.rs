//! The parsed form of a model file, kept across processes: reading Rajagopal2016.osim's
//! 875 kB into the multibody tree is most of the human FMU's start-up (about 27 million
//! instructions, a third of a 0.1 s run of the paper scenario), decoding it again from its
//! serialized form a small part of that.
//!
//! An entry is the file `<root>/<key>-<length>.model`, `key` the XXH3-128 digest of what the
//! parsed form depends on (the file's bytes and its name as errors and warnings show it, the
//! kinematics option, the entry format and [`READER_ID`], the fingerprint of the reader's
//! sources), `length` the file's size. It holds a header, that key, the XXH3-128 digest and
//! length of the payload and the payload, the model serialized with postcard, which gives
//! every number back bit for bit.
//!
//! - Optional: [`ENV_DIR`] names the directory (`off` turns the cache off), else
//!   `$XDG_CACHE_HOME/exo-cosim/models`, else `$HOME/.cache/exo-cosim/models`; with none
//!   known the cache is off. The FMU needs nothing of the master it runs in.
//! - Validated on read: an entry whose header, key, length or payload digest does not match,
//!   or whose payload does not decode, is refused, the file parsed again and the entry
//!   replaced; it never yields another model than the file's.
//! - Safe under concurrent processes: an entry is written to a private temporary file of the
//!   root and renamed into place, so a reader sees a whole entry or none; two processes that
//!   miss at once both write, and the last rename wins (the entries are equal).
//! - Bounded: the root holds at most [`ENV_MAX`] bytes (default [`DEFAULT_MAX_BYTES`]), the
//!   least recently used entries removed first. A root that cannot be created, is not the
//!   user's own or is writable by others, an entry larger than the bound and any write
//!   failure (a full disk) leave the model parsed as without the cache, and say why in the
//!   [`Outcome`] the FMU logs (category `logEvents`).

use crate::osim::{self, Kinematics, OsimError, OsimModel};
use serde::{de::DeserializeOwned, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};
use twox_hash::XxHash3_128;

/// The cache's directory, or `off`.
pub const ENV_DIR: &str = "EXO_COSIM_MODEL_CACHE";
/// The most bytes the cache may hold (a positive integer).
pub const ENV_MAX: &str = "EXO_COSIM_MODEL_CACHE_MAX_BYTES";
/// The bound without [`ENV_MAX`]: 256 MiB (Rajagopal2016's entry takes about 21 kB).
pub const DEFAULT_MAX_BYTES: u64 = 256 << 20;
/// The fingerprint of the sources of the reader, the tree and the XML parser and of
/// `Cargo.lock` (`build.rs`): another build's entries are other keys.
pub const READER_ID: &str = env!("EXO_OSIM_READER_ID");

/// The kind of an entry: the header it starts with and its file name's extension.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Format {
    pub head: &'static [u8],
    pub ext: &'static str,
}

impl Format {
    /// Header, key, payload digest and payload length.
    const fn prefix(&self) -> usize {
        self.head.len() + 16 + 16 + 8
    }
}

/// The parsed models' entries.
const MODEL: Format = Format { head: b"exo-cosim parsed osim model 1\n", ext: "model" };
/// The fitted muscle paths' entries (written by `src/fit_cache.rs`).
pub(crate) const FIT: Format = Format { head: b"exo-cosim fitted muscle paths 1\n", ext: "fit" };
/// The extensions of every kind of entry the bound counts.
const EXTS: [&str; 2] = [MODEL.ext, FIT.ext];
/// A temporary file older than this is left over from a killed process.
const STALE: Duration = Duration::from_secs(600);
/// The start of a temporary file's name.
const TMP: &str = ".tmp";

/// What the cache did for one read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The cache is off.
    Off,
    /// The model was read from this entry.
    Hit(PathBuf),
    /// The file was parsed and its entry written; `refused` says why an entry that was there
    /// could not be used.
    Stored {
        /// The entry written.
        entry: PathBuf,
        /// Why the entry found there was refused (`None`: there was none).
        refused: Option<String>,
    },
    /// The file was parsed and not kept, for this reason.
    NotStored(String),
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Outcome::Off => write!(f, "model cache off ({ENV_DIR}=off)"),
            Outcome::Hit(e) => write!(f, "parsed model read from the model cache: {}", e.display()),
            Outcome::Stored { entry, refused: None } => {
                write!(f, "parsed model kept in the model cache: {}", entry.display())
            }
            Outcome::Stored { entry, refused: Some(why) } => write!(
                f,
                "model cache entry {} refused ({why}): parsed again and replaced",
                entry.display()
            ),
            Outcome::NotStored(why) => write!(f, "parsed model not kept in the model cache: {why}"),
        }
    }
}

/// The cache's root and bound from the environment; `None` when it is off or no directory is
/// known; an error naming the variable when the bound is not a positive integer.
pub fn settings() -> Result<Option<(PathBuf, u64)>, String> {
    let dir = non_empty(ENV_DIR);
    if dir.as_deref() == Some(Path::new("off")) {
        return Ok(None);
    }
    let max = match std::env::var(ENV_MAX) {
        Err(_) => DEFAULT_MAX_BYTES,
        Ok(s) => match s.trim().parse::<u64>() {
            Ok(v) if v > 0 => v,
            _ => return Err(format!("{ENV_MAX}=\"{s}\": expected a positive integer")),
        },
    };
    let user_cache =
        || non_empty("XDG_CACHE_HOME").or_else(|| Some(non_empty("HOME")?.join(".cache")));
    let root = dir.or_else(|| Some(user_cache()?.join("exo-cosim").join("models")));
    Ok(root.map(|r| (r, max)))
}

/// An environment variable's value as a path, unless unset or empty.
fn non_empty(name: &str) -> Option<PathBuf> {
    std::env::var_os(name).filter(|v| !v.is_empty()).map(PathBuf::from)
}

/// Reads the model file `path` as [`osim::load_with`] does, through the cache `settings`
/// (from [`settings`]; `None`: off), the model's warnings naming the file `name` (e.g. as the
/// FMU's `model_file` wrote it, not the folder a master unpacked the FMU into this time): the
/// name is part of the key, so a name that does not change with the unpacking folder lets
/// every run find the entry. Errors are the reader's, whatever the cache does.
pub fn load_named(
    path: &Path,
    name: &str,
    kinematics: Kinematics,
    settings: Option<(PathBuf, u64)>,
) -> Result<(OsimModel, Outcome), OsimError> {
    let (_, bytes) = osim::read_model_file(path)?;
    let Some((root, max)) = settings else {
        return Ok((osim::parse_file_bytes(bytes, name, kinematics)?, Outcome::Off));
    };
    let file = name;
    let key = key(file, kinematics, &bytes);
    let entry = root.join(format!("{key:032x}-{}.{}", bytes.len(), MODEL.ext));
    let refused = match read_entry(MODEL, &entry, key, max) {
        Ok(model) => {
            touch(&entry);
            return Ok((model, Outcome::Hit(entry)));
        }
        Err(None) => None,
        Err(Some(why)) => Some(why),
    };
    let model = osim::parse_file_bytes(bytes, file, kinematics)?;
    let outcome = match store(MODEL, (&root, max), &entry, key, &model) {
        Ok(()) => Outcome::Stored { entry, refused },
        Err(why) => Outcome::NotStored(format!("{}: {why}", root.display())),
    };
    Ok((model, outcome))
}

/// The digest of everything the parsed form depends on.
fn key(file: &str, kinematics: Kinematics, bytes: &[u8]) -> u128 {
    let mut h = XxHash3_128::new();
    h.write(MODEL.head);
    h.write(READER_ID.as_bytes());
    h.write(&[match kinematics {
        Kinematics::OpenSim => 0,
        Kinematics::Exact => 1,
    }]);
    h.write(&(file.len() as u64).to_le_bytes());
    h.write(file.as_bytes());
    h.write(&(bytes.len() as u64).to_le_bytes());
    h.write(bytes);
    h.finish_128()
}

/// The value an entry of `format` holds, if it is whole and holds `key`'s value. `Err(None)`:
/// there is no entry; `Err(Some(why))`: there is one and it is refused.
pub(crate) fn read_entry<T: DeserializeOwned>(
    format: Format,
    entry: &Path,
    key: u128,
    max: u64,
) -> Result<T, Option<String>> {
    let meta = match std::fs::symlink_metadata(entry) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(None),
        Err(e) => return Err(Some(e.to_string())),
        Ok(m) => m,
    };
    private_entry(entry, &meta)?;
    if meta.len() > max {
        return Err(Some(format!("{} bytes, more than the bound", meta.len())));
    }
    let bytes = std::fs::read(entry).map_err(|e| Some(e.to_string()))?;
    decode(format, &bytes, key).map_err(Some)
}

/// An entry is read only from a root that is this user's own and private, and only if it is a
/// plain file of this user that nobody else may write: another user must not be able to plant
/// a model for this one (the key is computable from public bytes).
fn private_entry(entry: &Path, meta: &std::fs::Metadata) -> Result<(), Option<String>> {
    let root = entry.parent().unwrap_or(Path::new("."));
    let root_meta = std::fs::metadata(root).map_err(|e| Some(e.to_string()))?;
    if !cache_dir::is_own_private_dir(&root_meta) {
        return Err(Some(format!("{} is not this user's own private directory", root.display())));
    }
    if !cache_dir::is_own_private_file(meta) {
        return Err(Some("not a plain file of this user that only they may write".into()));
    }
    Ok(())
}

/// The value of an entry's bytes, checked against `format`, `key` and the payload's digest.
fn decode<T: DeserializeOwned>(format: Format, bytes: &[u8], key: u128) -> Result<T, String> {
    let (head, prefix) = (format.head, format.prefix());
    if bytes.len() < prefix || &bytes[..head.len()] != head {
        return Err("not an entry of this format".into());
    }
    let field = |at: usize| u128::from_le_bytes(bytes[at..at + 16].try_into().unwrap());
    if field(head.len()) != key {
        return Err("it holds another model".into());
    }
    let len_at = head.len() + 32;
    let len = u64::from_le_bytes(bytes[len_at..prefix].try_into().unwrap());
    let payload = &bytes[prefix..];
    if payload.len() as u64 != len {
        return Err(format!("{} bytes of payload where the header says {len}", payload.len()));
    }
    if XxHash3_128::oneshot(payload) != field(head.len() + 16) {
        return Err("the payload does not match its digest".into());
    }
    postcard::from_bytes(payload).map_err(|e| format!("the payload does not decode: {e}"))
}

/// The bytes of `value`'s entry of `format` under `key`.
fn encode<T: Serialize>(format: Format, key: u128, value: &T) -> Result<Vec<u8>, String> {
    let payload = postcard::to_stdvec(value).map_err(|e| format!("cannot serialize: {e}"))?;
    let mut out = Vec::with_capacity(format.prefix() + payload.len());
    out.extend_from_slice(format.head);
    out.extend_from_slice(&key.to_le_bytes());
    out.extend_from_slice(&XxHash3_128::oneshot(&payload).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// Marks an entry as just used (the bound removes the least recently used first).
pub(crate) fn touch(entry: &Path) {
    if let Ok(f) = std::fs::File::options().append(true).open(entry) {
        let _ = f.set_modified(SystemTime::now());
    }
}

/// Writes `value`'s entry of `format` at `entry` in `root` (bounded by `max` bytes): into a
/// private temporary file, renamed into place once whole.
pub(crate) fn store<T: Serialize>(
    format: Format,
    (root, max): (&Path, u64),
    entry: &Path,
    key: u128,
    value: &T,
) -> Result<(), String> {
    cache_dir::ensure_root(root)?;
    let bytes = encode(format, key, value)?;
    let need = bytes.len() as u64;
    if need > max {
        return Err(format!(
            "the entry needs {need} bytes, more than the bound of {max} ({ENV_MAX})"
        ));
    }
    make_room(root, max - need);
    let tmp = root.join(cache_dir::unique_name(TMP));
    let written = write_new(&tmp, &bytes).and_then(|()| std::fs::rename(&tmp, entry));
    written.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("cannot write the entry: {e}")
    })
}

/// Creates `path` (it must not exist) with `bytes`, flushed.
fn write_new(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::File::options().write(true).create_new(true).open(path)?;
    f.write_all(bytes)?;
    f.flush()
}

/// Removes the least recently used entries until the rest hold at most `budget` bytes, and
/// temporary files that killed processes left behind. A process reading a removed entry
/// still reads it whole (the file lives on while open).
fn make_room(root: &Path, budget: u64) {
    let Ok(read) = std::fs::read_dir(root) else { return };
    let now = SystemTime::now();
    let mut entries = Vec::new();
    for e in read.flatten() {
        let (name, Ok(meta)) = (e.file_name(), e.metadata()) else { continue };
        let used = meta.modified().unwrap_or(SystemTime::UNIX_EPOCH);
        let name = name.to_string_lossy();
        if name.starts_with(TMP) {
            if now.duration_since(used).is_ok_and(|age| age > STALE) {
                let _ = std::fs::remove_file(e.path());
            }
        } else if meta.is_file() && EXTS.iter().any(|x| name.ends_with(&format!(".{x}"))) {
            entries.push(cache_dir::Entry { used, size: meta.len(), path: e.path() });
        }
    }
    cache_dir::evict_lru(entries, budget, |path| std::fs::remove_file(path).is_ok());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_entry_decodes_to_the_model_it_was_made_from_and_refuses_any_change() {
        let text = crate::builtin::osim_text(75.0, 1.75).unwrap();
        let m = osim::parse(&text, "m.osim").unwrap();
        let k = key("m.osim", Kinematics::OpenSim, text.as_bytes());
        let bytes = encode(MODEL, k, &m).unwrap();
        assert_eq!(decode::<OsimModel>(MODEL, &bytes, k).unwrap(), m);
        // Another key (file name, kinematics, bytes) is another model.
        for other in [
            key("n.osim", Kinematics::OpenSim, text.as_bytes()),
            key("m.osim", Kinematics::Exact, text.as_bytes()),
            key("m.osim", Kinematics::OpenSim, b"x"),
        ] {
            assert_eq!(
                decode::<OsimModel>(MODEL, &bytes, other).unwrap_err(),
                "it holds another model"
            );
        }
        // Every single flipped bit and every truncation is refused.
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x10;
            assert!(decode::<OsimModel>(MODEL, &b, k).is_err(), "byte {i} flipped");
            assert!(decode::<OsimModel>(MODEL, &bytes[..i], k).is_err(), "cut at {i}");
        }
    }
}
