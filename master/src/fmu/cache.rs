//! A content-addressed cache of unpacked FMUs, so that a run unpacks nothing that an earlier
//! run (of any process of this user) unpacked already.
//!
//! An entry is the directory `<root>/<key>`, `key` the XXH3-128 digest of the FMU archive's
//! bytes and their length, holding what [`crate::archive::fmu_needs`] selects, a `.manifest`
//! (size and XXH3-128 digest of every file) and a `.lock` file:
//!
//! - A run takes a shared lock on `.lock` for as long as it uses the entry, then checks every
//!   file against the manifest, by its size, inode and status-change time (so an entry
//!   written to, truncated or half-deleted after it was made is detected, moved away and
//!   unpacked afresh; the digests in the manifest say what the files held), and sets the lock
//!   file's modification time (the entry's last use).
//! - A new entry is unpacked into a `cosim-master-<pid>-*` directory inside the root and
//!   renamed into place: two runs unpacking the same FMU at once both succeed, one rename
//!   wins and the other run uses the winner's entry. Leftovers of killed runs are removed like
//!   the master's temporary directories ([`crate::archive::remove_stale_temp_dirs`]).
//! - The root holds at most [`ENV_MAX`] bytes (default [`DEFAULT_MAX_BYTES`]): before a new
//!   entry is written the least recently used entries that no run holds are removed. An entry
//!   that does not fit, a root that cannot be created, is not the user's own or is writable by
//!   others, and any write failure (a full disk) leave the FMU to a temporary directory, as
//!   without the cache, with a warning.
//!
//! The root is [`ENV_DIR`] when set (`off` turns the cache off), else
//! `$XDG_CACHE_HOME/cosim-master/fmu`, else `$HOME/.cache/cosim-master/fmu`. An FMU that
//! writes into its own unpacked files spoils its entry for the next run, which detects it and
//! unpacks the FMU again.

use crate::archive::{self, Archive, Limits};
use crate::error::Error;
use std::fs::File;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use twox_hash::XxHash3_128;

/// The cache's directory, or `off`.
pub const ENV_DIR: &str = "COSIM_MASTER_CACHE";
/// The most bytes the cache may hold (a positive integer).
pub const ENV_MAX: &str = "COSIM_MASTER_CACHE_MAX_BYTES";
/// The cache's size bound without [`ENV_MAX`]: 2 GiB.
pub const DEFAULT_MAX_BYTES: u64 = 2 << 30;

const MANIFEST: &str = ".manifest";
const LOCK: &str = ".lock";
const MANIFEST_HEAD: &str = "cosim-master FMU cache entry 1";

/// Where an FMU was unpacked: a cache entry (held by a shared lock) or a temporary directory.
#[derive(Debug)]
pub enum Unpacked {
    /// An entry of the cache, held open by a shared lock so that no other process removes it.
    Cached {
        /// The entry's directory.
        dir: PathBuf,
        /// The entry's lock file, held with a shared lock while the entry is in use.
        _lock: File,
    },
    /// A temporary directory, removed when dropped (the cache was off or could not take the FMU).
    Temp(tempfile::TempDir),
}

impl Unpacked {
    /// The directory the FMU is unpacked in.
    pub fn path(&self) -> &Path {
        match self {
            Unpacked::Cached { dir, .. } => dir,
            Unpacked::Temp(t) => t.path(),
        }
    }

    /// Whether it is a cache entry (not a temporary directory).
    pub fn is_cached(&self) -> bool {
        matches!(self, Unpacked::Cached { .. })
    }
}

/// The cache's root and size bound from the environment; `None` when it is off or no
/// directory is known.
pub fn settings() -> Result<Option<(PathBuf, u64)>, Error> {
    let max = match std::env::var(ENV_MAX) {
        Err(_) => DEFAULT_MAX_BYTES,
        Ok(s) => s.trim().parse::<u64>().ok().filter(|&v| v > 0).ok_or_else(|| {
            Error::Usage(format!("{ENV_MAX}=\"{s}\": expected a positive integer"))
        })?,
    };
    let var = |n: &str| std::env::var_os(n).filter(|v| !v.is_empty()).map(PathBuf::from);
    let root = match var(ENV_DIR) {
        Some(d) if d == Path::new("off") => return Ok(None),
        Some(d) => Some(d),
        None => var("XDG_CACHE_HOME")
            .or_else(|| var("HOME").map(|h| h.join(".cache")))
            .map(|c| c.join("cosim-master").join("fmu")),
    };
    Ok(root.map(|r| (r, max)))
}

/// Unpacks the FMU `path` (shown as `shown` in a warning) through the cache, or into a
/// temporary directory when the cache is off or cannot take it.
pub fn unpack(path: &Path, shown: &str) -> Result<Unpacked, Error> {
    let Some((root, max)) = settings()? else {
        return Ok(Unpacked::Temp(archive::unpack_fmu(path)?));
    };
    match cached(path, &root, max) {
        Ok(u) => Ok(u),
        Err(why) => {
            // A bad FMU fails here again with the error it gives without the cache.
            let dir = archive::unpack_fmu(path)?;
            if !super::QUIET.load(std::sync::atomic::Ordering::Relaxed) {
                eprintln!(
                    "warning: the FMU cache {} cannot take {shown} ({why}); unpacked it to a \
                     temporary directory",
                    root.display()
                );
            }
            Ok(Unpacked::Temp(dir))
        }
    }
}

/// The cache's intact entry (when the cache is on) for an FMU of this digest and length, held
/// by its shared lock (a damaged one is moved away, and the answer is none). An `.ssp`'s
/// nested FMU that it finds is not written ([`crate::archive::deferred`]), and its component
/// loads from the entry held here, without checking it again.
pub fn hold(digest: u128, len: u64) -> Option<Unpacked> {
    let Ok(Some((root, _))) = settings() else { return None };
    cache_dir::ensure_root(&root).ok()?;
    use_entry(&root.join(format!("{digest:032x}-{len}")))
}

/// The cache's root when the cache is on and the root usable (the user's own, private).
pub fn usable_root() -> Option<PathBuf> {
    let (root, _) = settings().ok()??;
    cache_dir::ensure_root(&root).ok()?;
    Some(root)
}

/// The entry of `path` in the cache at `root`, made if need be.
fn cached(path: &Path, root: &Path, max: u64) -> Result<Unpacked, String> {
    if let Some(held) = archive::deferred::take_held(path) {
        return Ok(held);
    }
    let (digest, len) = match archive::extracted_digest(path) {
        Some(known) => known,
        None => {
            let bytes = std::fs::read(path).map_err(|e| format!("cannot read the FMU: {e}"))?;
            (XxHash3_128::oneshot(&bytes), bytes.len() as u64)
        }
    };
    let key = format!("{digest:032x}-{len}");
    cache_dir::ensure_root(root)?;
    let entry = root.join(&key);
    if let Some(u) = use_entry(&entry) {
        return Ok(u);
    }
    insert(path, root, &key, max)?;
    use_entry(&entry).ok_or_else(|| "the new entry was removed at once".to_string())
}

/// The entry at `dir` under a shared lock if it is complete and intact; a damaged entry is
/// moved away (and `None` returned, for the caller to unpack the FMU again).
fn use_entry(dir: &Path) -> Option<Unpacked> {
    let lock = File::open(dir.join(LOCK)).ok()?;
    lock.lock_shared().ok()?;
    if verify(dir).is_ok() {
        let _ = lock.set_modified(std::time::SystemTime::now());
        return Some(Unpacked::Cached { dir: dir.to_path_buf(), _lock: lock });
    }
    drop(lock);
    // Moved away only when no other run holds it (one that verified it before the damage).
    if File::open(dir.join(LOCK)).is_ok_and(|l| l.try_lock().is_ok()) {
        retire(dir);
    }
    None
}

/// What the manifest records of a file: its size, digest, inode and status-change time. A
/// file written, truncated, replaced or removed after the entry was made no longer matches
/// (the status-change time cannot be set back), and checking it costs a `stat`, not a read.
fn stamp(bytes_len: u64, digest: &str, meta: &std::fs::Metadata) -> String {
    format!("{bytes_len} {digest} {} {}.{:09}", meta.ino(), meta.ctime(), meta.ctime_nsec())
}

/// Every file of the manifest is there with the size, inode and status-change time recorded.
fn verify(dir: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(dir.join(MANIFEST)).map_err(|e| e.to_string())?;
    let mut lines = text.lines();
    if lines.next() != Some(MANIFEST_HEAD) {
        return Err("not a manifest".into());
    }
    for line in lines {
        let mut f = line.splitn(5, ' ');
        let fields: Vec<&str> = f.by_ref().take(4).collect();
        let (Some(rel), [size, digest, ..]) = (f.next(), fields.as_slice()) else {
            return Err(format!("bad manifest line {line:?}"));
        };
        let p = archive::normalize(Path::new(rel)).ok_or("a path outside the entry")?;
        let meta = std::fs::symlink_metadata(dir.join(&p)).map_err(|e| format!("{rel}: {e}"))?;
        let len = size.parse::<u64>().map_err(|_| format!("bad manifest line {line:?}"))?;
        if !meta.is_file() || format!("{} {rel}", stamp(len, digest, &meta)) != line {
            return Err(format!("{rel} differs from its manifest"));
        }
    }
    Ok(())
}

fn digest_of(bytes: &[u8]) -> String {
    format!("{:032x}", XxHash3_128::oneshot(bytes))
}

/// Moves a damaged or evicted entry out of the way (a rename, atomic for every reader) and
/// removes it; what cannot be removed now goes with the next clean-up of stale directories.
fn retire(dir: &Path) {
    let Some(root) = dir.parent() else { return };
    let Ok(trash) = archive::temp_dir_in(root) else { return };
    let target = trash.path().join("old");
    if std::fs::rename(dir, &target).is_ok() {
        let _ = std::fs::remove_dir_all(&target);
    }
}

/// Unpacks `path` as the entry `key`: into a private directory of the root, then renamed
/// into place (a lost race leaves the other run's entry).
fn insert(path: &Path, root: &Path, key: &str, max: u64) -> Result<(), String> {
    archive::remove_stale_temp_dirs(root);
    let mut zip = Archive::open(path, Limits::from_env().map_err(|e| e.to_string())?)
        .map_err(|e| e.to_string())?;
    let needed =
        zip.declared_size(&mut |rel| archive::fmu_needs(rel)).map_err(|e| e.to_string())?;
    if needed > max {
        return Err(format!("it needs {needed} bytes, more than the limit of {max} ({ENV_MAX})"));
    }
    make_room(root, max - needed);
    let tmp = archive::temp_dir_in(root).map_err(|e| e.to_string())?;
    // What is written may not exceed what the entries declare (room was made for that).
    let limits = zip.limits();
    zip.set_limits(Limits { total_bytes: limits.total_bytes.min(needed), ..limits });
    zip.extract(tmp.path(), &mut |rel| archive::fmu_needs(rel)).map_err(|e| e.to_string())?;
    write_manifest(tmp.path()).map_err(|e| format!("cannot write the manifest: {e}"))?;
    File::create(tmp.path().join(LOCK)).map_err(|e| e.to_string())?;
    match std::fs::rename(tmp.path(), root.join(key)) {
        Ok(()) => {
            let _ = tmp.keep();
            Ok(())
        }
        // Another run put the same entry in place first; ours goes with `tmp`.
        Err(_) if root.join(key).join(LOCK).exists() => Ok(()),
        Err(e) => Err(format!("cannot rename the new entry into place: {e}")),
    }
}

/// The manifest of the files below `dir`, sorted by path.
fn write_manifest(dir: &Path) -> std::io::Result<()> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d)? {
            let e = e?;
            if e.file_type()?.is_dir() {
                stack.push(e.path());
            } else if let Ok(rel) = e.path().strip_prefix(dir) {
                files.push(rel.to_path_buf());
            }
        }
    }
    files.sort();
    let mut text = format!("{MANIFEST_HEAD}\n");
    for rel in files {
        let bytes = std::fs::read(dir.join(&rel))?;
        let meta = std::fs::symlink_metadata(dir.join(&rel))?;
        let line = stamp(bytes.len() as u64, &digest_of(&bytes), &meta);
        text.push_str(&format!("{line} {}\n", rel.display()));
    }
    std::fs::write(dir.join(MANIFEST), text)
}

/// Bytes held by an entry, from its manifest (0 when it has none).
fn entry_size(dir: &Path) -> u64 {
    let Ok(text) = std::fs::read_to_string(dir.join(MANIFEST)) else { return 0 };
    text.lines().skip(1).filter_map(|l| l.split(' ').next()?.parse::<u64>().ok()).sum()
}

/// Removes the least recently used entries that no run holds until the rest hold at most
/// `budget` bytes.
fn make_room(root: &Path, budget: u64) {
    let Ok(read) = std::fs::read_dir(root) else { return };
    let entries: Vec<cache_dir::Entry> = read
        .flatten()
        .filter(|e| e.path().join(LOCK).is_file())
        .map(|e| {
            let used = std::fs::metadata(e.path().join(LOCK)).and_then(|m| m.modified());
            let (size, path) = (entry_size(&e.path()), e.path());
            cache_dir::Entry { used: used.unwrap_or(std::time::UNIX_EPOCH), size, path }
        })
        .collect();
    cache_dir::evict_lru(entries, budget, |dir| {
        let Ok(lock) = File::open(dir.join(LOCK)) else { return false };
        // An entry in use by a run is kept.
        let free = lock.try_lock().is_ok();
        if free {
            retire(dir);
        }
        free
    });
}

#[cfg(test)]
mod tests;
