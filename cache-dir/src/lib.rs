//! The mechanics shared by exo-cosim's caches (the master's unpacked FMUs, the human FMU's
//! parsed models and fitted muscle paths): a root directory that belongs to this process's
//! user alone, entries read only when nobody else may have written them, a size bound kept by
//! removing the least recently used entries, and unique names for the temporary files and
//! directories an entry is written into before it is renamed into place.
//!
//! Every check fails closed: where this process's user cannot be told, no directory or file
//! counts as theirs, and the caches are not used.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;
use std::time::SystemTime;

/// The user id this process creates files as, or `None` when it cannot be told (then nothing
/// counts as the user's own). On Linux the owner of `/proc/self`; elsewhere the owner of a
/// file this process creates in the temporary directory and removes at once. Found once.
#[cfg(unix)]
pub fn my_uid() -> Option<u32> {
    use std::os::unix::fs::MetadataExt;
    static UID: OnceLock<Option<u32>> = OnceLock::new();
    *UID.get_or_init(|| {
        if let Ok(m) = std::fs::metadata("/proc/self") {
            return Some(m.uid());
        }
        let probe = std::env::temp_dir().join(unique_name(".uid-probe"));
        let file = std::fs::File::options().write(true).create_new(true).open(&probe).ok()?;
        let uid = file.metadata().ok().map(|m| m.uid());
        let _ = std::fs::remove_file(&probe);
        uid
    })
}

/// Whether `meta` is this user's own directory that nobody else may write to.
pub fn is_own_private_dir(meta: &std::fs::Metadata) -> bool {
    meta.is_dir() && owned_unshared(meta)
}

/// Whether `meta` (of a path not followed through a link) is a plain file of this user that
/// nobody else may write to.
pub fn is_own_private_file(meta: &std::fs::Metadata) -> bool {
    meta.is_file() && owned_unshared(meta)
}

#[cfg(unix)]
fn owned_unshared(meta: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    my_uid().is_some_and(|uid| uid == meta.uid()) && meta.mode() & 0o022 == 0
}

/// Without Unix owners and modes the file system's own access control stands.
#[cfg(not(unix))]
fn owned_unshared(_meta: &std::fs::Metadata) -> bool {
    true
}

/// Creates `root` (readable and writable by this user alone) when it is missing, and checks
/// that it is (or links to) this user's own directory that nobody else may write to: an error
/// saying which of these failed.
pub fn ensure_root(root: &Path) -> Result<(), String> {
    let fail = |e: std::io::Error| format!("cannot create it: {e}");
    if !root.is_dir() {
        std::fs::create_dir_all(root).map_err(fail)?;
        restrict(root).map_err(fail)?;
    }
    let meta = std::fs::metadata(root).map_err(fail)?;
    if !is_own_private_dir(&meta) {
        return Err("it is not this user's own directory, or others may write to it".into());
    }
    Ok(())
}

#[cfg(unix)]
fn restrict(root: &Path) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(root, std::fs::Permissions::from_mode(0o700))
}

#[cfg(not(unix))]
fn restrict(_root: &Path) -> std::io::Result<()> {
    Ok(())
}

/// One entry of a cache, as the bound sees it.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Entry {
    /// When it was last used.
    pub used: SystemTime,
    /// The bytes it holds.
    pub size: u64,
    /// Where it is.
    pub path: PathBuf,
}

/// Removes entries, the least recently used first, until the rest hold at most `budget`
/// bytes. `remove` removes one and says whether it did (an entry in use may be kept); ties of
/// last use go by size, then path, so that the same cache always loses the same entries.
/// Returns the bytes the kept entries hold.
pub fn evict_lru(
    mut entries: Vec<Entry>,
    budget: u64,
    mut remove: impl FnMut(&Path) -> bool,
) -> u64 {
    entries.sort();
    let mut total: u64 = entries.iter().map(|e| e.size).sum();
    for e in entries {
        if total <= budget {
            break;
        }
        if remove(&e.path) {
            total -= e.size;
        }
    }
    total
}

/// A name no other process or thread of this machine uses at the same time:
/// `<prefix>-<pid>-<nanoseconds>-<sequence>`.
pub fn unique_name(prefix: &str) -> String {
    static SEQ: AtomicU64 = AtomicU64::new(0);
    let nanos = SystemTime::now().duration_since(SystemTime::UNIX_EPOCH).unwrap_or_default();
    let seq = SEQ.fetch_add(1, Ordering::Relaxed);
    format!("{prefix}-{}-{}-{seq}", std::process::id(), nanos.as_nanos())
}

#[cfg(test)]
mod tests;
