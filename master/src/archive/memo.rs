//! The digests of an `.ssp`'s nested FMUs, kept beside the FMU cache, so that a later run of
//! the same `.ssp` finds their cache entries without inflating the FMUs again to hash them
//! (3.4 MB for the paper scenario, about 6 % of a 0.1 s run's instructions).
//!
//! A memo is the file `<cache>/ssp-digests/<digest of the .ssp's canonical path>`. It holds
//! the `.ssp`'s identity when written (device, inode, size, modification and status-change
//! times, path) and, per entry, the CRC-32 and sizes the archive's directory declares with the
//! XXH3-128 digest and length of the bytes. It is used only while the `.ssp` has that identity
//! (any write to the file changes its status-change time, which cannot be set back; the
//! cache's manifests rely on the same) and for an entry whose declared CRC-32 and sizes are
//! the memo's (so an `.ssp` rewritten with the same size within the file system's timestamp
//! resolution is still told apart by its entries' CRC-32); anything else is hashed from the
//! bytes and the memo rewritten (a private file renamed into place). Only the digests of
//! FMUs the cache held are noted (a run that finds none writes no memo). A deferred FMU written later is checked against its digest again
//! ([`super::deferred`]). Off with the cache; at most [`MAX_MEMOS`] memos, the oldest removed
//! first; a memo that cannot be written is simply not kept.

use std::collections::BTreeMap;
use std::io::Write;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use twox_hash::XxHash3_128;

/// What the archive's directory declares of an entry: CRC-32, compressed and uncompressed size.
pub(super) type Stamp = (u32, u64, u64);
/// Entry name → its stamp, and the digest and length of its bytes.
type Entries = BTreeMap<String, (Stamp, (u128, u64))>;

const DIR: &str = "ssp-digests";
const HEAD: &str = "cosim-master ssp digests 1";
/// The most memos kept (each a few hundred bytes).
pub(super) const MAX_MEMOS: usize = 256;

/// The memo of one `.ssp`: what it held when read, and what this run adds.
pub(super) struct Memo {
    file: PathBuf,
    identity: String,
    entries: Entries,
    changed: bool,
}

impl Memo {
    /// The memo of `ssp` in the FMU cache `root` (empty when there is none, or it is another
    /// file's or outdated), `m` the status of the `.ssp` as opened (not of whatever the path
    /// names now); `None` when the `.ssp` cannot be identified.
    pub(super) fn open(root: &Path, ssp: &Path, m: &std::fs::Metadata) -> Option<Memo> {
        let canon = ssp.canonicalize().ok()?;
        let identity = format!(
            "{} {} {} {}.{:09} {}.{:09} {}",
            m.dev(),
            m.ino(),
            m.len(),
            m.mtime(),
            m.mtime_nsec(),
            m.ctime(),
            m.ctime_nsec(),
            canon.display()
        );
        let name = format!("{:032x}", XxHash3_128::oneshot(canon.as_os_str().as_bytes()));
        let file = root.join(DIR).join(name);
        let entries = std::fs::read_to_string(&file)
            .ok()
            .and_then(|text| read(&text, &identity))
            .unwrap_or_default();
        Some(Memo { file, identity, entries, changed: false })
    }

    /// The digest and length of entry `rel`, if the memo has it with this stamp.
    pub(super) fn get(&self, rel: &Path, stamp: Stamp) -> Option<(u128, u64)> {
        let (s, hash) = self.entries.get(rel.to_str()?)?;
        (*s == stamp).then_some(*hash)
    }

    /// Notes the digest and length of entry `rel` with its stamp.
    pub(super) fn put(&mut self, rel: &Path, stamp: Stamp, hash: (u128, u64)) {
        // A name that is not text, or would break the line format, is not kept.
        let Some(name) = rel.to_str().filter(|n| !n.contains('\n')) else { return };
        self.entries.insert(name.to_string(), (stamp, hash));
        self.changed = true;
    }

    /// Writes the memo if this run added to it (a private file renamed into place), and
    /// removes the oldest memos beyond [`MAX_MEMOS`]. Failures leave it unwritten.
    pub(super) fn save(self) {
        let Some(dir) = self.file.parent().filter(|_| self.changed) else { return };
        if std::fs::create_dir_all(dir).is_err() {
            return;
        }
        let mut text = format!("{HEAD}\n{}\n", self.identity);
        for (name, ((crc, packed, size), (digest, len))) in &self.entries {
            text.push_str(&format!("{crc:08x} {packed} {size} {digest:032x} {len} {name}\n"));
        }
        let Ok(mut tmp) = tempfile::NamedTempFile::new_in(dir) else { return };
        if tmp.write_all(text.as_bytes()).is_ok() && tmp.persist(&self.file).is_ok() {
            prune(dir);
        }
    }
}

/// The entries of a memo's text, if it is a memo of the file with this identity.
fn read(text: &str, identity: &str) -> Option<Entries> {
    let mut lines = text.lines();
    if lines.next()? != HEAD || lines.next()? != identity {
        return None;
    }
    let mut out = BTreeMap::new();
    for line in lines {
        let mut f = line.splitn(6, ' ');
        let mut next = || f.next();
        let crc = u32::from_str_radix(next()?, 16).ok()?;
        let packed = next()?.parse().ok()?;
        let size = next()?.parse().ok()?;
        let digest = u128::from_str_radix(next()?, 16).ok()?;
        let len = next()?.parse().ok()?;
        out.insert(next()?.to_string(), ((crc, packed, size), (digest, len)));
    }
    Some(out)
}

/// Removes the least recently written memos of `dir` beyond [`MAX_MEMOS`].
fn prune(dir: &Path) {
    let Ok(read) = std::fs::read_dir(dir) else { return };
    let mut memos: Vec<(std::time::SystemTime, PathBuf)> = read
        .flatten()
        .filter_map(|e| Some((e.metadata().ok()?.modified().ok()?, e.path())))
        .collect();
    if memos.len() > MAX_MEMOS {
        memos.sort();
        for (_, p) in &memos[..memos.len() - MAX_MEMOS] {
            let _ = std::fs::remove_file(p);
        }
    }
}
