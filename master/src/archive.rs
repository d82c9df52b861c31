//! Bounded, selective extraction of `.ssp` and `.fmu` archives into the master's temporary
//! directories, and the clean-up of directories that dead runs left behind.
//!
//! Every extraction is bounded by [`Limits`] (total uncompressed bytes, number of entries,
//! compression ratio of one entry), counted on the bytes actually inflated, not on the sizes
//! the archive declares. Entry names that leave the directory (`../x`, absolute paths) are
//! refused. Only the entries a caller selects are written.
//!
//! Temporary directories are named `cosim-master-<pid>-<random>`, so that a later run can tell
//! whether the process that made one is still alive ([`remove_stale_temp_dirs`]).

use crate::error::Error;
use crate::fmu::cache::Unpacked;
use std::fs::File;
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};
use twox_hash::XxHash3_128;

/// Bounds on what one archive may unpack to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Uncompressed bytes written from one archive, all entries together.
    pub total_bytes: u64,
    /// Entries in the archive's directory (the whole archive, not only the selected ones).
    pub entries: usize,
    /// Uncompressed / compressed size of one entry, checked for entries larger than
    /// [`RATIO_FLOOR`] bytes (small files of repeated text legitimately compress ~1000:1).
    pub ratio: u64,
}

/// Entries up to this many uncompressed bytes are not subject to the ratio limit.
pub const RATIO_FLOOR: u64 = 1 << 20;

/// The environment variables that override [`Limits::DEFAULT`].
pub const ENV_TOTAL: &str = "COSIM_MASTER_MAX_UNPACKED_BYTES";
/// Overrides [`Limits::entries`].
pub const ENV_ENTRIES: &str = "COSIM_MASTER_MAX_ENTRIES";
/// Overrides [`Limits::ratio`].
pub const ENV_RATIO: &str = "COSIM_MASTER_MAX_RATIO";

impl Limits {
    /// 4 GiB in total, 100,000 entries, ratio 1000.
    pub const DEFAULT: Limits = Limits { total_bytes: 4 << 30, entries: 100_000, ratio: 1000 };

    /// The defaults, each overridden by its environment variable when set (a positive integer).
    pub fn from_env() -> Result<Limits, Error> {
        fn var(name: &str, default: u64) -> Result<u64, Error> {
            match std::env::var(name) {
                Err(_) => Ok(default),
                Ok(s) => s.trim().parse::<u64>().ok().filter(|&v| v > 0).ok_or_else(|| {
                    Error::Usage(format!("{name}=\"{s}\": expected a positive integer"))
                }),
            }
        }
        let d = Limits::DEFAULT;
        Ok(Limits {
            total_bytes: var(ENV_TOTAL, d.total_bytes)?,
            entries: usize::try_from(var(ENV_ENTRIES, d.entries as u64)?).unwrap_or(usize::MAX),
            ratio: var(ENV_RATIO, d.ratio)?,
        })
    }
}

/// An opened zip archive with the name it is shown by in messages.
pub struct Archive {
    path: PathBuf,
    shown: String,
    zip: zip::ZipArchive<File>,
    /// The opened file's status (`fstat`): what the `.ssp` memo identifies it by, so that a
    /// file swapped in at the same path between a `stat` and the opening is not mistaken for it.
    meta: Option<std::fs::Metadata>,
    limits: Limits,
    written: u64,
}

fn archive_error(file: &str, message: String) -> Error {
    Error::Archive { file: file.to_string(), message }
}

/// `a/./b` → `a/b`; `None` for names with `..`, a root or a prefix.
pub fn normalize(rel: &Path) -> Option<PathBuf> {
    let mut out = PathBuf::new();
    for c in rel.components() {
        match c {
            Component::Normal(p) => out.push(p),
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(out)
}

impl Archive {
    /// Opens `path` as a zip archive and checks its entry count.
    pub fn open(path: &Path, limits: Limits) -> Result<Archive, Error> {
        deferred::materialize(path)?;
        Archive::open_written(path, limits)
    }

    /// [`Archive::open`] of a file that is not a deferred source (an `.ssp` a deferred FMU
    /// comes from, which [`deferred::materialize`] opens while it holds its record).
    fn open_written(path: &Path, limits: Limits) -> Result<Archive, Error> {
        let shown = path.display().to_string();
        let f = File::open(path).map_err(|e| Error::io(path, e))?;
        let meta = f.metadata().ok();
        let zip = zip::ZipArchive::new(f)
            .map_err(|e| archive_error(&shown, format!("not a zip archive ({e})")))?;
        if zip.len() > limits.entries {
            return Err(archive_error(
                &shown,
                format!(
                    "{} entries, more than the limit of {} (set {ENV_ENTRIES} to raise it)",
                    zip.len(),
                    limits.entries
                ),
            ));
        }
        Ok(Archive { path: path.to_path_buf(), shown, zip, meta, limits, written: 0 })
    }

    /// The archive's name as messages show it.
    pub fn shown(&self) -> &str {
        &self.shown
    }

    /// The limits its entries are unpacked under.
    pub fn limits(&self) -> Limits {
        self.limits
    }

    /// Bounds the rest of the extraction by `limits` (the bytes written so far count).
    pub fn set_limits(&mut self, limits: Limits) {
        self.limits = limits;
    }

    /// The uncompressed size the archive declares for the file entries `wanted` selects.
    pub fn declared_size(&mut self, wanted: &mut dyn FnMut(&Path) -> bool) -> Result<u64, Error> {
        let mut total = 0u64;
        for (i, rel) in self.files()? {
            if wanted(&rel) {
                let e = self
                    .zip
                    .by_index_raw(i)
                    .map_err(|e| archive_error(&self.shown, format!("entry {i}: {e}")))?;
                total = total.saturating_add(e.size());
            }
        }
        Ok(total)
    }

    /// The file entries (index, normalized name), in archive order; an entry whose name leaves
    /// the archive's directory is an error (zip slip).
    pub fn files(&mut self) -> Result<Vec<(usize, PathBuf)>, Error> {
        let mut out = Vec::with_capacity(self.zip.len());
        for i in 0..self.zip.len() {
            let entry = self
                .zip
                .by_index_raw(i)
                .map_err(|e| archive_error(&self.shown, format!("entry {i}: {e}")))?;
            let rel = entry.enclosed_name().and_then(|p| normalize(&p)).ok_or_else(|| {
                archive_error(
                    &self.shown,
                    format!("entry \"{}\" points outside the archive", entry.name()),
                )
            })?;
            if !entry.is_dir() {
                out.push((i, rel));
            }
        }
        Ok(out)
    }

    /// Reads one entry into memory (bounded like an extraction); `None` if it is absent.
    pub fn read(&mut self, name: &str) -> Result<Option<Vec<u8>>, Error> {
        let Some(i) = self.zip.index_for_name(name) else { return Ok(None) };
        let mut buf = Vec::new();
        self.copy_entry(i, &mut buf)?;
        Ok(Some(buf))
    }

    /// Writes every file entry for which `wanted` is true below `dir`; returns how many.
    pub fn extract(
        &mut self,
        dir: &Path,
        wanted: &mut dyn FnMut(&Path) -> bool,
    ) -> Result<usize, Error> {
        let mut n = 0;
        for (i, _, out) in self.selected(dir, wanted)? {
            let mut file = File::create(&out).map_err(|e| Error::io(&out, e))?;
            self.copy_entry(i, &mut file)?;
            file.flush().map_err(|e| Error::io(&out, e))?;
            n += 1;
        }
        Ok(n)
    }

    /// The sources `wanted` selects, each inflated and hashed without being stored (or its
    /// digest taken from the [`memo`] of this `.ssp`, when it has one for the entry as the
    /// archive declares it now): one for which `cached(digest, len)` gives the cache's entry
    /// is not written, the entry kept for its load (see [`deferred`]); the others are
    /// inflated again into their file, hashed as they are written, and their digest noted for
    /// [`extracted_digest`]. Returns how many were selected.
    fn extract_sources(
        &mut self,
        dir: &Path,
        wanted: &mut dyn FnMut(&Path) -> bool,
        cached: &dyn Fn(u128, u64) -> Option<Unpacked>,
        memo_root: Option<&Path>,
    ) -> Result<usize, Error> {
        let opened = self.meta.as_ref();
        let mut digests =
            memo_root.zip(opened).and_then(|(root, m)| memo::Memo::open(root, &self.path, m));
        let mut n = 0;
        for (i, rel, out) in self.selected(dir, wanted)? {
            let stamp = self.stamp(i)?;
            let known = digests.as_ref().and_then(|m| m.get(&rel, stamp));
            let hash = match known {
                Some(hash) => hash,
                None => {
                    let mut h = Hashing::new(std::io::sink());
                    self.copy_entry(i, &mut h)?;
                    // The bytes count once against the limits: again if they are written.
                    self.written -= h.len;
                    (h.hash.finish_128(), h.len)
                }
            };
            if let Some(held) = cached(hash.0, hash.1) {
                // Remembered only for sources the cache holds: what the memo is for.
                if let Some(m) = digests.as_mut().filter(|_| known.is_none()) {
                    m.put(&rel, stamp, hash);
                }
                deferred::defer(&out, (&self.path, &rel), hash, dir, held);
            } else {
                self.write_hashed(i, &out)?;
            }
            n += 1;
        }
        if let Some(m) = digests {
            m.save();
        }
        Ok(n)
    }

    /// What the archive's directory declares of entry `i`: its CRC-32, compressed and
    /// uncompressed sizes.
    fn stamp(&mut self, i: usize) -> Result<memo::Stamp, Error> {
        let e = self
            .zip
            .by_index_raw(i)
            .map_err(|e| archive_error(&self.shown, format!("entry {i}: {e}")))?;
        Ok((e.crc32(), e.compressed_size(), e.size()))
    }

    /// Inflates entry `i` into the file `out` and notes its digest for [`extracted_digest`].
    fn write_hashed(&mut self, i: usize, out: &Path) -> Result<(), Error> {
        let file = File::create(out).map_err(|e| Error::io(out, e))?;
        let mut w = Hashing::new(file);
        self.copy_entry(i, &mut w)?;
        w.flush().map_err(|e| Error::io(out, e))?;
        note_digest(out, &w.inner, w.hash.finish_128(), w.len);
        Ok(())
    }

    /// The file entries `wanted` selects: index, name and path below `dir` (whose directory
    /// is made).
    fn selected(
        &mut self,
        dir: &Path,
        wanted: &mut dyn FnMut(&Path) -> bool,
    ) -> Result<Vec<(usize, PathBuf, PathBuf)>, Error> {
        let mut out = Vec::new();
        for (i, rel) in self.files()? {
            if wanted(&rel) {
                let path = dir.join(&rel);
                create_parent(&path)?;
                out.push((i, rel, path));
            }
        }
        Ok(out)
    }

    /// Inflates entry `i` into `w`, counting the bytes against the limits as they come.
    fn copy_entry(&mut self, i: usize, w: &mut dyn Write) -> Result<(), Error> {
        let limits = self.limits;
        let shown = self.shown.clone();
        let mut entry =
            self.zip.by_index(i).map_err(|e| archive_error(&shown, format!("entry {i}: {e}")))?;
        let name = entry.name().to_string();
        let compressed = entry.compressed_size().max(1);
        // The declared sizes first (refused before anything is written), then the bytes as
        // they are inflated (a header may understate the size).
        let declared = entry.size();
        if declared > RATIO_FLOOR && declared / compressed > limits.ratio {
            return Err(archive_error(&shown, format!(
                "entry \"{name}\": {compressed} compressed bytes declare {declared} (ratio over {}; set {ENV_RATIO} to raise it)",
                limits.ratio
            )));
        }
        let mut buf = vec![0u8; 64 * 1024];
        let mut size = 0u64;
        loop {
            let k = entry
                .read(&mut buf)
                .map_err(|e| archive_error(&shown, format!("cannot extract \"{name}\": {e}")))?;
            if k == 0 {
                return Ok(());
            }
            size += k as u64;
            self.written += k as u64;
            if self.written > limits.total_bytes {
                return Err(archive_error(&shown, format!(
                    "entry \"{name}\": unpacking would exceed the limit of {} bytes in total (set {ENV_TOTAL} to raise it)",
                    limits.total_bytes
                )));
            }
            if size > RATIO_FLOOR && size / compressed > limits.ratio {
                return Err(archive_error(&shown, format!(
                    "entry \"{name}\": {compressed} compressed bytes inflate to more than {size} (ratio over {}; set {ENV_RATIO} to raise it)",
                    limits.ratio
                )));
            }
            w.write_all(&buf[..k])
                .map_err(|e| archive_error(&shown, format!("cannot extract \"{name}\": {e}")))?;
        }
    }
}

/// The entries of an FMU that the master uses: `modelDescription.xml`, the binaries for this
/// platform (the whole folder: a binary may load libraries beside it) and `resources/`.
pub fn fmu_needs(rel: &Path) -> bool {
    rel == Path::new("modelDescription.xml")
        || rel.starts_with("binaries/linux64")
        || rel.starts_with("resources")
}

/// Unpacks what [`fmu_needs`] of the FMU `path` into a new temporary directory.
pub fn unpack_fmu(path: &Path) -> Result<tempfile::TempDir, Error> {
    let mut zip = Archive::open(path, Limits::from_env()?)?;
    let dir = temp_dir()?;
    zip.extract(dir.path(), &mut |rel| fmu_needs(rel))?;
    Ok(dir)
}

/// First stage of unpacking an `.ssp`: `SystemStructure.ssd` and the `.ssv` parameter files
/// (read while the SSD is parsed). The FMUs follow with [`extract_sources`] once the SSD says
/// which are used.
pub fn unpack_ssp_structure(path: &Path) -> Result<(tempfile::TempDir, Archive), Error> {
    let mut zip = Archive::open(path, Limits::from_env()?)?;
    let dir = temp_dir()?;
    zip.extract(dir.path(), &mut |rel| {
        rel == Path::new("SystemStructure.ssd")
            || rel.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssv"))
    })?;
    Ok((dir, zip))
}

/// Second stage: the files the components name (their paths resolved below `dir`). A source
/// that is not in the archive is left for the loader to report with its SSD line.
/// `cached(digest, len)` gives the FMU cache's entry of an FMU, held, if it has one: such a
/// source is not written (the component loads from that entry; [`deferred::materialize`]
/// writes it for whoever needs the file). `memo_root`: the FMU cache's root, where the
/// sources' digests are remembered for the next run of this `.ssp` ([`memo`]).
pub fn extract_sources<'a>(
    zip: &mut Archive,
    dir: &Path,
    sources: impl Iterator<Item = &'a Path>,
    cached: &dyn Fn(u128, u64) -> Option<Unpacked>,
    memo_root: Option<&Path>,
) -> Result<usize, Error> {
    let wanted: std::collections::HashSet<PathBuf> =
        sources.filter_map(|p| p.strip_prefix(dir).ok().and_then(normalize)).collect();
    zip.extract_sources(dir, &mut |rel| wanted.contains(rel), cached, memo_root)
}

fn create_parent(out: &Path) -> Result<(), Error> {
    match out.parent() {
        Some(p) => std::fs::create_dir_all(p).map_err(|e| Error::io(p, e)),
        None => Ok(()),
    }
}

/// Writes `bytes` to `out` and notes their digest for [`extracted_digest`].
fn write_noted(out: &Path, bytes: &[u8], digest: u128) -> Result<(), Error> {
    let mut file = File::create(out).map_err(|e| Error::io(out, e))?;
    file.write_all(bytes).and_then(|()| file.flush()).map_err(|e| Error::io(out, e))?;
    note_digest(out, &file, digest, bytes.len() as u64);
    Ok(())
}

/// A writer that hashes what it writes.
struct Hashing<W> {
    inner: W,
    hash: XxHash3_128,
    len: u64,
}

impl<W: Write> Hashing<W> {
    fn new(inner: W) -> Hashing<W> {
        Hashing { inner, hash: XxHash3_128::new(), len: 0 }
    }
}

impl<W: Write> Write for Hashing<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let k = self.inner.write(buf)?;
        self.hash.write(&buf[..k]);
        self.len += k as u64;
        Ok(k)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// What this process extracted: file → (digest, length, modification time when written).
type Noted = std::collections::HashMap<PathBuf, (u128, u64, std::time::SystemTime)>;
static EXTRACTED: std::sync::Mutex<Option<Noted>> = std::sync::Mutex::new(None);

/// Notes a file just extracted. Files that no longer exist (their run's temporary directory is
/// gone) are forgotten first, so the map holds only the live runs' files and a process that
/// runs many scenarios does not grow.
fn note_digest(path: &Path, file: &File, digest: u128, len: u64) {
    let Ok(mtime) = file.metadata().and_then(|m| m.modified()) else { return };
    if let Ok(mut m) = EXTRACTED.lock() {
        let m = m.get_or_insert_with(Default::default);
        m.retain(|p, _| p.exists());
        m.insert(path.to_path_buf(), (digest, len, mtime));
    }
}

/// The XXH3-128 digest and length of a file this process extracted with [`extract_sources`]
/// (an FMU out of an `.ssp`), if it is still as written; the FMU cache then need not read it
/// again.
pub fn extracted_digest(path: &Path) -> Option<(u128, u64)> {
    if let Some(known) = deferred::digest(path) {
        return Some(known);
    }
    let meta = std::fs::metadata(path).ok()?;
    let m = EXTRACTED.lock().ok()?;
    let &(digest, len, mtime) = m.as_ref()?.get(path)?;
    (meta.len() == len && meta.modified().ok()? == mtime).then_some((digest, len))
}

/// The prefix of this process's temporary directories.
fn temp_prefix() -> String {
    format!("cosim-master-{}-", std::process::id())
}

/// A new temporary directory `cosim-master-<pid>-<random>` (removed when the handle drops).
pub fn temp_dir() -> Result<tempfile::TempDir, Error> {
    temp_dir_in(&std::env::temp_dir())
}

/// [`temp_dir`] in `parent` (the FMU cache's private directories).
pub fn temp_dir_in(parent: &Path) -> Result<tempfile::TempDir, Error> {
    tempfile::Builder::new()
        .prefix(&temp_prefix())
        .tempdir_in(parent)
        .map_err(|e| Error::io(parent, e))
}

/// The process id in a name `cosim-master-<pid>-…`.
fn owner_pid(name: &str) -> Option<u32> {
    let rest = name.strip_prefix("cosim-master-")?;
    let (pid, tail) = rest.split_once('-')?;
    if tail.is_empty() || pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    pid.parse().ok()
}

/// Removes the `cosim-master-<pid>-*` directories in `parent` whose process is no longer
/// running (an interrupted or killed run). Returns the removed paths. Directories of live
/// processes, symbolic links and anything not named that way are left alone; errors (another
/// user's directory) are ignored.
pub fn remove_stale_temp_dirs(parent: &Path) -> Vec<PathBuf> {
    let mut removed = Vec::new();
    let Ok(entries) = std::fs::read_dir(parent) else { return removed };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(pid) = name.to_str().and_then(owner_pid) else { continue };
        let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
        if !is_dir || pid == std::process::id() || process_alive(pid) {
            continue;
        }
        if std::fs::remove_dir_all(e.path()).is_ok() {
            removed.push(e.path());
        }
    }
    removed
}

/// Whether a process with this id exists (Linux: `/proc/<pid>`).
fn process_alive(pid: u32) -> bool {
    Path::new("/proc").join(pid.to_string()).exists()
}

pub mod deferred;
mod memo;
mod sweep;
pub use sweep::{remove_stale_temp_dirs_now_and_then, STAMP, SWEEP_INTERVAL};

#[cfg(test)]
mod tests;
