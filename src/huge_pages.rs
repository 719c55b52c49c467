//! The program's memory in 2 MB pages where glibc can ask for them: it starts itself once
//! more with `GLIBC_TUNABLES=glibc.malloc.hugetlb=1`, a setting glibc reads only at start.
//!
//! A 1600×1200 figure's colour, depth, readback and image are each 7.7 MB, and the kernel
//! gives a new block its 4 KB pages one fault at a time, zeroed: 17 000 faults in one
//! figure, a quarter of its time on a software rasteriser (Mesa's allocations go through
//! glibc's `malloc` as ours do). Asked for transparent huge pages (`madvise`, what most
//! distributions' kernels grant on request), the same figure takes 8 300 faults and 2–9 %
//! less time. Starting again costs about 3 ms, so only runs that draw raster images do it
//! (`Cli::draws_raster_images`). Off Linux with glibc, and wherever the user has chosen a
//! `hugetlb` tunable, nothing changes.

use std::ffi::{OsStr, OsString};

/// The tunable, as glibc spells it.
const HUGE_PAGES: &str = "glibc.malloc.hugetlb=1";

/// The `GLIBC_TUNABLES` to start again with, given the current one; `None` where it already
/// says how malloc should use huge pages (the user's choice, or this program's own restart).
pub fn tunables_with_huge_pages(current: Option<&OsStr>) -> Option<OsString> {
    match current {
        Some(tunables) if tunables.to_string_lossy().contains("glibc.malloc.hugetlb") => None,
        Some(tunables) if !tunables.is_empty() => {
            let mut with = tunables.to_os_string();
            with.push(":");
            with.push(HUGE_PAGES);
            Some(with)
        }
        _ => Some(HUGE_PAGES.into()),
    }
}

/// Starts this program again, with the same arguments and the tunable set, where that is
/// needed and possible; returns (and the program goes on as it is) where it is not.
/// Call it at the start of `main`, before any thread exists.
pub fn restart_with_huge_pages() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        use std::os::unix::process::CommandExt;
        let Some(tunables) =
            tunables_with_huge_pages(std::env::var_os("GLIBC_TUNABLES").as_deref())
        else {
            return;
        };
        let Ok(program) = std::env::current_exe() else {
            return;
        };
        let mut arguments = std::env::args_os();
        let name = arguments.next().unwrap_or_else(|| program.clone().into());
        // `exec` returns only where it failed; then the program goes on without.
        let _ = std::process::Command::new(&program)
            .arg0(name)
            .args(arguments)
            .env("GLIBC_TUNABLES", tunables)
            .exec();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tunable_is_added_once_and_never_over_the_users_own() {
        assert_eq!(
            tunables_with_huge_pages(None),
            Some("glibc.malloc.hugetlb=1".into())
        );
        assert_eq!(
            tunables_with_huge_pages(Some(OsStr::new(""))),
            Some("glibc.malloc.hugetlb=1".into())
        );
        assert_eq!(
            tunables_with_huge_pages(Some(OsStr::new("glibc.malloc.arena_max=2"))),
            Some("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1".into())
        );
        // Restarted already, or the user's choice (0: no huge pages).
        for chosen in [
            "glibc.malloc.hugetlb=1",
            "glibc.malloc.hugetlb=0",
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=2",
        ] {
            assert_eq!(tunables_with_huge_pages(Some(OsStr::new(chosen))), None);
        }
    }
}
