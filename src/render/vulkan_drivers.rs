//! Which Vulkan drivers the loader opens: on a Linux machine with no GPU at all, Mesa's
//! software driver (lavapipe) alone. Otherwise the loader opens and starts every driver
//! installed (Debian's mesa-vulkan-drivers brings Intel's two and AMD's with lavapipe) only
//! for each to find no device: 8–20 ms of every cold start, measured with
//! `cargo bench --bench figure_timing`.

/// Device nodes through which a Vulkan driver reaches a GPU: Mesa's and most vendors' render
/// nodes, NVIDIA's own, WSL's paravirtual GPU, Qualcomm's KGSL.
const GPU_DEVICE_NODES: [&str; 4] = ["/dev/dri/renderD", "/dev/nvidia", "/dev/dxg", "/dev/kgsl"];

/// The loader's variables by which a user picks drivers; where any is set, theirs stands.
const USER_CHOICES: [&str; 5] = [
    "VK_ICD_FILENAMES",
    "VK_DRIVER_FILES",
    "VK_ADD_DRIVER_FILES",
    "VK_LOADER_DRIVERS_SELECT",
    "VK_LOADER_DRIVERS_DISABLE",
];

/// Where driver manifests are installed (the loader's default search path on Linux).
const MANIFEST_DIRS: [&str; 3] = [
    "/etc/vulkan/icd.d",
    "/usr/local/share/vulkan/icd.d",
    "/usr/share/vulkan/icd.d",
];

/// The loader's glob for lavapipe's manifest (`lvp_icd.x86_64.json` and the like).
pub const LAVAPIPE: &str = "*lvp_icd*";

/// What decides the choice, as found on the machine.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DriverFacts {
    /// Paths of the device nodes present under /dev (and /dev/dri).
    pub device_nodes: Vec<String>,
    /// Whether the user set any of the loader's driver variables.
    pub user_chose: bool,
    /// File names of the driver manifests installed.
    pub manifests: Vec<String>,
}

/// The value for `VK_LOADER_DRIVERS_SELECT`, when the loader should open lavapipe alone:
/// no GPU device node, no choice of the user's, and lavapipe installed.
pub fn software_only(facts: &DriverFacts) -> Option<&'static str> {
    let has_gpu = facts.device_nodes.iter().any(|node| {
        GPU_DEVICE_NODES
            .iter()
            .any(|prefix| node.starts_with(prefix))
    });
    let lavapipe = facts.manifests.iter().any(|m| m.starts_with("lvp_icd"));
    (!has_gpu && !facts.user_chose && lavapipe).then_some(LAVAPIPE)
}

/// The facts of this machine and process.
pub fn probe() -> DriverFacts {
    let names_in = |dir: &str| -> Vec<String> {
        std::fs::read_dir(dir)
            .map(|entries| {
                entries
                    .filter_map(|e| e.ok())
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default()
    };
    let device_nodes = ["/dev", "/dev/dri"]
        .iter()
        .flat_map(|dir| names_in(dir).into_iter().map(move |n| format!("{dir}/{n}")))
        .collect();
    DriverFacts {
        device_nodes,
        user_chose: USER_CHOICES
            .iter()
            .any(|name| std::env::var_os(name).is_some()),
        manifests: MANIFEST_DIRS.iter().flat_map(|d| names_in(d)).collect(),
    }
}

/// Points the Vulkan loader at lavapipe alone where `software_only` says so.
///
/// # Safety
/// Sets an environment variable: call it before any other thread exists (first thing in
/// `main`).
pub unsafe fn open_only_the_software_driver_without_a_gpu() {
    if !cfg!(target_os = "linux") {
        return;
    }
    if let Some(select) = software_only(&probe()) {
        // SAFETY: the caller guarantees that no other thread exists yet.
        unsafe { std::env::set_var("VK_LOADER_DRIVERS_SELECT", select) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn facts(nodes: &[&str], user_chose: bool, manifests: &[&str]) -> DriverFacts {
        DriverFacts {
            device_nodes: nodes.iter().map(|s| s.to_string()).collect(),
            user_chose,
            manifests: manifests.iter().map(|s| s.to_string()).collect(),
        }
    }

    const DEBIAN: [&str; 4] = [
        "intel_icd.x86_64.json",
        "intel_hasvk_icd.x86_64.json",
        "lvp_icd.x86_64.json",
        "radeon_icd.x86_64.json",
    ];

    #[test]
    fn a_machine_without_a_gpu_opens_lavapipe_alone() {
        let server = facts(&["/dev/null", "/dev/tty", "/dev/shm"], false, &DEBIAN);
        assert_eq!(software_only(&server), Some(LAVAPIPE));
    }

    #[test]
    fn any_gpu_node_a_user_s_choice_or_no_lavapipe_leaves_the_loader_alone() {
        for gpu in [
            "/dev/dri/renderD128",
            "/dev/nvidia0",
            "/dev/nvidiactl",
            "/dev/dxg",
            "/dev/kgsl-3d0",
        ] {
            let machine = facts(&["/dev/null", gpu], false, &DEBIAN);
            assert_eq!(software_only(&machine), None, "{gpu}");
        }
        assert_eq!(software_only(&facts(&["/dev/null"], true, &DEBIAN)), None);
        let no_lavapipe = facts(&["/dev/null"], false, &["radeon_icd.x86_64.json"]);
        assert_eq!(software_only(&no_lavapipe), None);
        // A card node without a render node (a display controller alone) is no GPU.
        let display_only = facts(&["/dev/dri/card0"], false, &DEBIAN);
        assert_eq!(software_only(&display_only), Some(LAVAPIPE));
    }

    #[test]
    fn the_probe_reads_this_machine() {
        let here = probe();
        assert!(here.device_nodes.iter().any(|n| n == "/dev/null"));
    }
}
