use super::*;
use std::time::Duration;

fn entry(secs: u64, size: u64, name: &str) -> Entry {
    Entry { used: SystemTime::UNIX_EPOCH + Duration::from_secs(secs), size, path: name.into() }
}

#[test]
fn the_least_recently_used_go_first_until_the_rest_fit() {
    let entries = vec![entry(30, 10, "c"), entry(10, 10, "a"), entry(20, 10, "b")];
    let mut gone = Vec::new();
    let kept = evict_lru(entries, 15, |p| {
        gone.push(p.to_path_buf());
        true
    });
    assert_eq!(gone, [PathBuf::from("a"), PathBuf::from("b")]);
    assert_eq!(kept, 10);
}

#[test]
fn an_entry_that_cannot_be_removed_is_counted_as_kept() {
    let entries = vec![entry(10, 10, "held"), entry(20, 10, "b"), entry(30, 10, "c")];
    let mut gone = Vec::new();
    let kept = evict_lru(entries, 10, |p| {
        let removed = p != Path::new("held");
        if removed {
            gone.push(p.to_path_buf());
        }
        removed
    });
    assert_eq!(gone, [PathBuf::from("b"), PathBuf::from("c")]);
    assert_eq!(kept, 10);
}

#[test]
fn nothing_is_removed_within_the_budget() {
    let kept = evict_lru(vec![entry(1, 5, "a"), entry(2, 5, "b")], 10, |_| panic!("removed"));
    assert_eq!(kept, 10);
}

#[cfg(unix)]
#[test]
fn a_new_root_is_private_and_a_shared_one_is_refused() {
    use std::os::unix::fs::PermissionsExt;
    let base = tempfile::tempdir().unwrap();
    let root = base.path().join("a").join("cache");
    ensure_root(&root).unwrap();
    let mode = std::fs::metadata(&root).unwrap().permissions().mode();
    assert_eq!(mode & 0o777, 0o700);
    std::fs::set_permissions(&root, std::fs::Permissions::from_mode(0o777)).unwrap();
    let err = ensure_root(&root).unwrap_err();
    assert!(err.contains("others may write"), "{err}");
    // A link stands for the directory it leads to.
    let real = base.path().join("real");
    ensure_root(&real).unwrap();
    let link = base.path().join("link");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    ensure_root(&link).unwrap();
    std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o775)).unwrap();
    assert!(ensure_root(&link).is_err());
}

#[cfg(unix)]
#[test]
fn this_users_files_are_their_own_and_shared_ones_are_not() {
    use std::os::unix::fs::{MetadataExt, PermissionsExt};
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("f");
    std::fs::write(&file, b"x").unwrap();
    let meta = std::fs::symlink_metadata(&file).unwrap();
    assert_eq!(my_uid(), Some(meta.uid()));
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o600)).unwrap();
    assert!(is_own_private_file(&std::fs::symlink_metadata(&file).unwrap()));
    assert!(!is_own_private_dir(&std::fs::symlink_metadata(&file).unwrap()));
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o620)).unwrap();
    assert!(!is_own_private_file(&std::fs::symlink_metadata(&file).unwrap()));
}

#[test]
fn unique_names_differ_within_a_process() {
    let a = unique_name(".tmp");
    let b = unique_name(".tmp");
    assert_ne!(a, b);
    assert!(a.starts_with(&format!(".tmp-{}-", std::process::id())));
}
