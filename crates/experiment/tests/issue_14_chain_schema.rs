//! Issue 14: the experiment schema for URDF arms — the shipped experiments load, and every
//! bad input is refused with the file, the key, the value and what was expected.

use std::path::{Path, PathBuf};

use fuzzymap_experiment::chain::{
    is_chain_experiment, load_chain, parse_chain, ChainMapSettings, TaskKind,
};

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

/// A scratch folder holding `files`.
fn scratch(name: &str, files: &[(&str, &str)]) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fuzzymap-i14-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    for (f, text) in files {
        std::fs::write(d.join(f), text).unwrap();
    }
    d
}

const GAINS: &str = "[controllers]\npd = { kp = 1.0, kd = 1.0 }\nmbt = { kp = 1.0, kd = 1.0 }\n\
                     full = { kp = 1.0, kd = 1.0 }\n";
const LINE3: &str = "[trajectory]\nkind = \"line\"\nstart = [0.3, 0.0, 0.2]\n\
                     end = [0.3, 0.1, 0.2]\nmove_time_s = 1.0\n";

fn err(text: &str, base: &Path) -> String {
    parse_chain(text, "t.toml", Some(base))
        .unwrap_err()
        .to_string()
}

#[test]
fn the_shipped_experiments_load() {
    for (file, joints, task) in [
        ("experiments/planar3.toml", 3, TaskKind::Planar),
        ("experiments/ur5-position.toml", 3, TaskKind::Position),
        ("experiments/so100-position.toml", 3, TaskKind::Position),
    ] {
        let text = std::fs::read_to_string(repo(file)).unwrap();
        assert!(is_chain_experiment(&text), "{file}");
        let e = load_chain(&repo(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(e.joints(), joints, "{file}");
        assert_eq!(e.task, task, "{file}");
        assert!(e.trajectory.build::<3>().is_ok(), "{file}");
    }
    let pose = load_chain(&repo("experiments/ur5-pose.toml")).unwrap();
    assert_eq!((pose.joints(), pose.task), (6, TaskKind::Pose));
    assert!(pose.trajectory.build::<6>().is_ok());
    assert_eq!(
        load_chain(&repo("experiments/ur5-position.toml"))
            .unwrap()
            .joint_names,
        ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint"]
    );
    assert!(!is_chain_experiment(fuzzymap_experiment::PAPER_TOML));
}

#[test]
fn a_redundant_arm_is_refused_for_the_square_laws() {
    let urdf = repo("crates/chain/tests/data/panda.urdf");
    let text = format!(
        "[arm]\nurdf = {:?}\ntool = \"panda_hand\"\ntask = \"position\"\n\
         locked = {{ panda_finger_joint1 = 0.0, panda_finger_joint2 = 0.0 }}\n{GAINS}{LINE3}",
        urdf.display().to_string()
    );
    let e = err(&text, Path::new("/"));
    for part in [
        "t.toml",
        "arm.task",
        "7 moving joints",
        "square task Jacobian",
        "no null-space term",
    ] {
        assert!(e.contains(part), "{part}: {e}");
    }
}

const TWO: &str = r#"<robot name="two"><link name="base"/>
  <link name="a"><inertial><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="c"><inertial><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="tip"/>
  <joint name="j1" type="JOINTKIND"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="20" velocity="4"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="20" velocity="4"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="20" velocity="4"/></joint>
  <joint name="tip_fixed" type="fixed"><parent link="c"/><child link="tip"/>
    <origin xyz="0.2 0 0"/></joint></robot>"#;

fn fixture(name: &str, kind: &str) -> PathBuf {
    scratch(name, &[("arm.urdf", &TWO.replace("JOINTKIND", kind))])
}

#[test]
fn urdf_errors_name_the_file_and_the_element() {
    let d = fixture("floating", "floating");
    let text =
        format!("[arm]\nurdf = \"arm.urdf\"\ntool = \"tip\"\ntask = \"position\"\n{GAINS}{LINE3}");
    let e = err(&text, &d);
    assert!(
        e.contains("t.toml") && e.contains("arm.urdf") && e.contains("floating"),
        "{e}"
    );

    let d = fixture("tool", "revolute");
    let e = err(&text.replace("\"tip\"", "\"gripper\""), &d);
    assert!(e.contains("gripper"), "unknown tool: {e}");

    let e = err(
        &text.replace(
            "task = \"position\"",
            "task = \"position\"\nlocked = { elbow = 0.0 }",
        ),
        &d,
    );
    assert!(e.contains("elbow"), "unknown locked joint: {e}");

    let e = err(&text.replace("arm.urdf", "missing.urdf"), &d);
    assert!(e.contains("missing.urdf") && e.contains("arm.urdf"), "{e}");
}

#[test]
fn a_fixture_arm_loads_with_drives() {
    let d = fixture("ok", "revolute");
    let text = format!(
        "[arm]\nurdf = \"arm.urdf\"\ntool = \"tip\"\ntask = \"position\"\n\
         [arm.drives.j2]\ngear_ratio = 50.0\nviscous_nm_s_rad = 0.5\n{GAINS}{LINE3}"
    );
    let e = parse_chain(&text, "t.toml", Some(&d)).unwrap();
    assert_eq!(e.joint_names, ["j1", "j2", "j3"]);
    let (name, drive) = &e.spec.drives[0];
    assert_eq!(name, "j2");
    assert!((drive.gear_ratio - 50.0).abs() < 1e-15 && (drive.viscous - 0.5).abs() < 1e-15);
    // the fmt gains default to mbt's; the run length to the trajectory's
    assert_eq!(e.gains.fmt, e.gains.mbt);
    assert!((e.sim.duration_s - 1.0).abs() < 1e-15);
}

#[test]
fn schema_errors_name_the_key_and_what_was_expected() {
    let d = fixture("schema", "revolute");
    let arm = "[arm]\nurdf = \"arm.urdf\"\ntool = \"tip\"\ntask = \"position\"\n";
    let cases = [
        (
            format!("{arm}[controllers]\npd = {{ kp = 1.0, kd = 1.0 }}\n{LINE3}"),
            vec!["controllers.mbt.kp", "no default gains"],
        ),
        (
            format!(
                "{arm}{GAINS}{}",
                LINE3.replace("[0.3, 0.0, 0.2]", "[0.3, 0.0]")
            ),
            vec!["trajectory.start", "2 numbers", "3 numbers", "x, y, z"],
        ),
        (
            format!("{arm}[arm.drives.j1]\ngear_ratio = -2.0\n{GAINS}{LINE3}"),
            vec!["arm.drives.j1.gear_ratio", "-2", "> 0"],
        ),
        (
            format!("{arm}{GAINS}{LINE3}[simulation]\ninitial_q_guess_rad = [0.0]\n"),
            vec!["simulation.initial_q_guess_rad", "3 finite numbers"],
        ),
        (
            format!("{}{GAINS}{LINE3}", arm.replace("position", "pose")),
            vec!["arm.task", "\"pose\" (6 coordinates) for 3 moving joints"],
        ),
        (
            format!("{arm}colour = \"red\"\n{GAINS}{LINE3}"),
            vec!["colour", "line 5"],
        ),
    ];
    for (text, parts) in cases {
        let e = err(&text, &d);
        for p in parts {
            assert!(e.contains(p), "{p}: {e}");
        }
    }
}

#[test]
fn mapping_settings_default_are_read_and_checked() {
    let d = fixture("mapping", "revolute");
    let arm = "[arm]\nurdf = \"arm.urdf\"\ntool = \"tip\"\ntask = \"position\"\n";
    let plain = parse_chain(&format!("{arm}{GAINS}{LINE3}"), "t.toml", Some(&d)).unwrap();
    assert_eq!(plain.mapping, ChainMapSettings::default());
    let text = format!(
        "{arm}{GAINS}{LINE3}[mapping]\nmfs_per_input = 2\noutput = \"constant\"\nepochs = 5\n\
         box_margin_rad = 0.2\npoints_per_joint = 4\n"
    );
    let set = parse_chain(&text, "t.toml", Some(&d)).unwrap().mapping;
    assert_eq!(
        (
            set.mfs_per_input,
            set.linear_outputs,
            set.epochs,
            set.points_per_joint
        ),
        (2, false, 5, 4)
    );
    assert!((set.box_margin_rad - 0.2).abs() < 1e-15);
    let cases = [
        (
            "mfs_per_input = 9",
            vec!["mapping.mfs_per_input", "9", "from 2 to 7"],
        ),
        (
            "output = \"cubic\"",
            vec!["mapping.output", "cubic", "\"linear\" or \"constant\""],
        ),
        (
            "box_margin_rad = 0.0",
            vec!["mapping.box_margin_rad", "(0, 1]"],
        ),
        (
            "points_per_joint = 1",
            vec!["mapping.points_per_joint", "from 2 to 50"],
        ),
        ("mfs = 3", vec!["mfs"]),
    ];
    for (line, parts) in cases {
        let e = err(&format!("{arm}{GAINS}{LINE3}[mapping]\n{line}\n"), &d);
        for p in parts {
            assert!(e.contains(p), "{p}: {e}");
        }
    }
}

#[test]
fn mapping_inputs_are_read_with_their_structure_and_bad_ones_refused() {
    use fuzzymap_mapping::nd::MapInput;
    let d = fixture("mapping-inputs", "revolute");
    let arm = "[arm]\nurdf = \"arm.urdf\"\ntool = \"tip\"\ntask = \"position\"\n";
    let read = |line: &str| {
        parse_chain(
            &format!("{arm}{GAINS}{LINE3}[mapping]\n{line}\n"),
            "t.toml",
            Some(&d),
        )
        .map(|e| e.mapping)
    };
    let set = read("inputs = [\"q2+q3\", \"z\", \"rho\"]\njoint_sums = true").unwrap();
    assert_eq!(
        set.inputs,
        Some(vec![
            MapInput::JointSum { first: 1, last: 2 },
            MapInput::Task(2),
            MapInput::Radius
        ])
    );
    assert!(set.joint_sums && set.structured(TaskKind::Position));
    // q1, theta, x or y turn with joint 1: plain maps.
    for list in [
        "[\"q1\", \"q2\", \"q3\"]",
        "[\"theta\", \"q2\"]",
        "[\"x\", \"y\", \"z\"]",
    ] {
        let set = read(&format!("inputs = {list}")).unwrap();
        assert!(!set.structured(TaskKind::Position), "{list}");
    }
    assert!(ChainMapSettings::default().structured(TaskKind::Position));
    let cases = [
        (
            "inputs = [\"q4\"]",
            vec!["mapping.inputs", "\"q4\"", "q1 … q3"],
        ),
        (
            "inputs = [\"phi\"]",
            vec!["mapping.inputs", "\"phi\"", "x, y, z"],
        ),
        (
            "inputs = [\"q2+q4\"]",
            vec!["mapping.inputs", "q2+q4", "consecutive"],
        ),
        ("inputs = [\"q2\", \"q2\"]", vec!["mapping.inputs", "twice"]),
        ("inputs = []", vec!["mapping.inputs", "1 to 8"]),
        ("inputs = \"q2\"", vec!["inputs"]),
        ("joint_sums = 1", vec!["joint_sums"]),
    ];
    for (line, parts) in cases {
        let e = read(line).unwrap_err().to_string();
        for p in parts {
            assert!(e.contains(p), "{line}: {p}: {e}");
        }
    }
}
