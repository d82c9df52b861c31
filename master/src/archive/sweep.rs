//! The start-up sweep of dead runs' temporary directories, at most once per
//! [`SWEEP_INTERVAL`]: a stamp file in the directory swept records when it last ran, so that a
//! run in a busy temporary directory (thousands of entries) does not list it every time.

use super::remove_stale_temp_dirs;
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

/// The least time between two sweeps of one directory.
pub const SWEEP_INTERVAL: Duration = Duration::from_secs(60);
/// The stamp's name (no `cosim-master-<pid>-` form: a sweep never takes it for a run's).
pub const STAMP: &str = ".cosim-master-swept";

/// [`remove_stale_temp_dirs`] of `parent` unless the stamp there says a sweep ran less than
/// `interval` ago; a missing, unreadable or future stamp sweeps. The stamp is touched before
/// the sweep (two concurrent runs may both sweep: harmless). Returns the removed paths.
pub fn remove_stale_temp_dirs_now_and_then(parent: &Path, interval: Duration) -> Vec<PathBuf> {
    let stamp = parent.join(STAMP);
    let modified = std::fs::symlink_metadata(&stamp).and_then(|m| m.modified());
    if modified.is_ok_and(|t| t.elapsed().is_ok_and(|age| age < interval)) {
        return Vec::new();
    }
    touch(&stamp);
    remove_stale_temp_dirs(parent)
}

/// Creates `stamp` or sets its modification time to now; never follows a symbolic link;
/// failures (a read-only directory) are ignored: the next run sweeps again.
fn touch(stamp: &Path) {
    let opened = std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .custom_flags(libc::O_NOFOLLOW)
        .open(stamp);
    if let Ok(f) = opened {
        let _ = f.set_modified(SystemTime::now());
    }
}
