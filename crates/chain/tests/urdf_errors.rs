//! The URDF reader: what it accepts (continuous, prismatic, branches merged or refused) and
//! every error, with the file, line and names it reports.

use fuzzymap_chain::{Chain, ChainError, ChainSpec, JointKind, UrdfChain};

/// A robot from link and joint snippets; `base` is the root.
fn robot(body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<robot name=\"t\">\n<link name=\"base\"/>\n{body}\n</robot>\n"
    )
}

const ROD: &str = r#"<inertial><origin xyz="0.5 0 0"/><mass value="2"/>
  <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#;

fn link(name: &str) -> String {
    format!("<link name=\"{name}\">{ROD}</link>")
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
         <origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 2\"/>{extra}</joint>"
    )
}

fn read<const N: usize>(text: &str, spec: &ChainSpec) -> Result<UrdfChain<f64, N>, ChainError> {
    UrdfChain::from_str_named(text, "t.urdf", spec)
}

#[test]
fn continuous_is_revolute_without_limits_and_axes_are_normalised() {
    let text = robot(&format!(
        "{}{}",
        link("a"),
        joint("j", "continuous", "base", "a", "")
    ));
    let c = read::<1>(&text, &ChainSpec::new("a")).expect("reads");
    let l = &c.chain.links()[0];
    assert_eq!(l.kind, JointKind::Revolute);
    assert_eq!(
        l.axis.map(f64::to_bits),
        [0.0, 0.0, 1.0f64].map(f64::to_bits)
    );
    assert!(l.limits.lower == f64::NEG_INFINITY && l.limits.upper == f64::INFINITY);
    assert_eq!(c.joint_names, ["j"]);
}

#[test]
fn prismatic_cart_with_pendulum_has_the_closed_form_inertia() {
    // Cart (1 kg) on x, a pendulum (2 kg point at 0.5 m along x, I_c = 0.1 about z).
    let text = robot(&format!(
        "<link name=\"cart\"><inertial><mass value=\"1\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" \
         iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>{}\
         <joint name=\"x\" type=\"prismatic\"><parent link=\"base\"/><child link=\"cart\"/>\
         <axis xyz=\"1 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/></joint>\
         <joint name=\"th\" type=\"revolute\"><parent link=\"cart\"/><child link=\"a\"/>\
         <limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/><axis xyz=\"0 0 1\"/></joint>",
        link("a")
    ));
    let c = read::<2>(&text, &ChainSpec::new("a")).expect("reads").chain;
    assert_eq!(c.links()[0].kind, JointKind::Prismatic);
    assert_eq!(c.links()[0].limits.upper.to_bits(), 1.0f64.to_bits());
    let th: f64 = 0.7;
    let b = c.mass_matrix(&[0.3, th]);
    // B = [[m_c + m, −m l sin θ], [·, I_c + m l²]].
    let expected = [
        [3.0, -2.0 * 0.5 * th.sin()],
        [-2.0 * 0.5 * th.sin(), 0.1 + 2.0 * 0.25],
    ];
    for i in 0..2 {
        for j in 0..2 {
            assert!(
                (b[i][j] - expected[i][j]).abs() < 1e-14,
                "B{i}{j} = {}",
                b[i][j]
            );
        }
    }
    let p = c.forward_kinematics(&[0.3, th]);
    assert!((p.translation[0] - 0.3).abs() < 1e-15);
}

fn expect_err<const N: usize>(text: &str, spec: &ChainSpec) -> ChainError {
    match read::<N>(text, spec) {
        Err(e) => e,
        Ok(c) => panic!("expected an error, read {:?}", c.joint_names),
    }
}

#[test]
fn unsupported_joint_types_name_the_line() {
    for kind in ["floating", "planar", "spherical"] {
        let text = robot(&format!(
            "{}{}",
            link("a"),
            joint("j", kind, "base", "a", "")
        ));
        let e = expect_err::<1>(&text, &ChainSpec::new("a"));
        assert!(
            matches!(&e, ChainError::UnsupportedJoint { line: 5, joint, .. } if joint == "j"),
            "{e}"
        );
        assert!(
            e.to_string().starts_with("t.urdf:5: joint `j` has type"),
            "{e}"
        );
    }
}

#[test]
fn a_moving_mimic_joint_is_refused_and_a_locked_one_merged() {
    let body = format!(
        "{}{}{}{}",
        link("a"),
        link("b"),
        joint("j1", "revolute", "base", "a", ""),
        joint("j2", "revolute", "a", "b", "<mimic joint=\"j1\"/>")
    );
    let e = expect_err::<2>(&robot(&body), &ChainSpec::new("b"));
    assert!(
        matches!(&e, ChainError::Mimic { joint, of, .. } if joint == "j2" && of == "j1"),
        "{e}"
    );
    let c = read::<1>(&robot(&body), &ChainSpec::new("b").lock("j2", 0.0)).expect("locked mimic");
    // Both rods on one body: 4 kg.
    assert_eq!(c.chain.links()[0].inertia.mass.to_bits(), 4.0f64.to_bits());
}

#[test]
fn branches_off_the_tool_path_are_refused_unless_fixed_or_locked() {
    let body = format!(
        "{}{}{}{}",
        link("a"),
        link("side"),
        joint("j1", "revolute", "base", "a", ""),
        joint("side_joint", "revolute", "a", "side", "")
    );
    let e = expect_err::<1>(&robot(&body), &ChainSpec::new("a"));
    assert!(
        matches!(&e, ChainError::NotSerial { joint, base, tool, .. }
            if joint == "side_joint" && base == "base" && tool == "a"),
        "{e}"
    );
    // Choosing the other branch's tip as the tool makes it the chain.
    let c = read::<2>(&robot(&body), &ChainSpec::new("side")).expect("chain to side");
    assert_eq!(c.joint_names, ["j1", "side_joint"]);
    // Locking the branch merges it: 2 kg + 2 kg on body 1.
    let c = read::<1>(&robot(&body), &ChainSpec::new("a").lock("side_joint", 0.5)).expect("locked");
    assert_eq!(c.chain.links()[0].inertia.mass.to_bits(), 4.0f64.to_bits());
}

#[test]
fn a_moving_body_without_inertial_is_refused() {
    let body = format!(
        "<link name=\"a\"/>{}",
        joint("j", "revolute", "base", "a", "")
    );
    let e = expect_err::<1>(&robot(&body), &ChainSpec::new("a"));
    assert!(
        matches!(&e, ChainError::MissingInertial { joint, link, .. } if joint == "j" && link == "a"),
        "{e}"
    );
}

#[test]
fn names_counts_and_numbers_are_checked() {
    let body = format!("{}{}", link("a"), joint("j", "revolute", "base", "a", ""));
    let text = robot(&body);
    let e = expect_err::<1>(&text, &ChainSpec::new("nowhere"));
    assert!(
        matches!(
            &e,
            ChainError::Name {
                what: "tool link",
                ..
            }
        ),
        "{e}"
    );
    let e = expect_err::<1>(&text, &ChainSpec::new("a").lock("nope", 0.0));
    assert!(
        matches!(
            &e,
            ChainError::Name {
                what: "locked joint",
                ..
            }
        ),
        "{e}"
    );
    let e = expect_err::<1>(&text, &ChainSpec::new("base"));
    assert!(matches!(&e, ChainError::NotSerial { .. }), "{e}");
    let fixed = robot(&format!(
        "{}{}",
        link("a"),
        joint("j", "fixed", "base", "a", "")
    ));
    let e = expect_err::<1>(&fixed, &ChainSpec::new("a"));
    assert!(
        matches!(
            &e,
            ChainError::Name {
                what: "tool link",
                ..
            }
        ),
        "{e}"
    );
    let e = expect_err::<2>(&text, &ChainSpec::new("a"));
    assert!(
        matches!(
            &e,
            ChainError::JointCount {
                found: 1,
                expected: 2,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("(j)"), "{e}");
    let bad = text.replace("value=\"2\"", "value=\"two\"");
    let e = expect_err::<1>(&bad, &ChainSpec::new("a"));
    assert!(
        matches!(&e, ChainError::Malformed { element: "mass", key: "value", value, line: 4, .. } if value == "two"),
        "{e}"
    );
    let bad = text.replace("xyz=\"0 0 0.1\"", "xyz=\"0 0\"");
    let e = expect_err::<1>(&bad, &ChainSpec::new("a"));
    assert!(
        matches!(
            &e,
            ChainError::Malformed {
                element: "origin",
                key: "xyz",
                ..
            }
        ),
        "{e}"
    );
    let e = expect_err::<1>(&text.replace("</robot>", ""), &ChainSpec::new("a"));
    assert!(matches!(&e, ChainError::Xml { .. }), "{e}");
    let drive = fuzzymap_chain::JointDrive {
        gear_ratio: 0.0,
        ..Default::default()
    };
    let e = expect_err::<1>(&text, &ChainSpec::new("a").drive("j", drive));
    assert!(
        matches!(
            &e,
            ChainError::InvalidLink {
                index: 0,
                key: "gear_ratio",
                ..
            }
        ),
        "{e}"
    );
    let two_roots = text.replace("</robot>", "<link name=\"loose\"/></robot>");
    let e = expect_err::<1>(&two_roots, &ChainSpec::new("a"));
    assert!(
        matches!(&e, ChainError::Name { what: "link", name, .. } if name == "loose"),
        "{e}"
    );
    let mut chain = Chain::<f64, 1>::from_urdf_str(&text, &ChainSpec::new("a")).expect("reads");
    let e = chain
        .set_gravity([0.0, f64::NAN, 0.0])
        .expect_err("NaN gravity");
    assert!(
        matches!(e, ChainError::InvalidParameter { key: "gravity", .. }),
        "{e}"
    );
    // Gravity along −z, the axis along z: no gravity torque; along x it acts.
    assert!(chain.gravity_torque(&[0.3])[0].abs() < 1e-15);
    chain.set_gravity([-9.81, 0.0, 0.0]).expect("finite");
    let expected = -9.81 * 2.0 * 0.5 * 0.3f64.sin();
    assert!((chain.gravity_torque(&[0.3])[0] - expected).abs() < 1e-12);
}

#[test]
fn singular_inertia_is_reported_by_forward_dynamics() {
    let body = format!(
        "<link name=\"a\"><inertial><mass value=\"0\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" \
         iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>{}",
        joint("j", "revolute", "base", "a", "")
    );
    let c = read::<1>(&robot(&body), &ChainSpec::new("a")).expect("massless but present");
    let e = c
        .chain
        .forward_dynamics(&[0.0], &[0.0], &[1.0])
        .expect_err("singular");
    assert!(
        matches!(e, ChainError::NotPositiveDefinite { index: 0, .. }),
        "{e}"
    );
}
