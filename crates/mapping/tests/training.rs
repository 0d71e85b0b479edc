//! Training every setup with the defaults gives errors in a sane range, and margins that hold.

use fuzzymap_mapping::ElementId;
use fuzzymap_mapping::{train_all, Domain, MappingConfig, MappingReport};

use crate::common::arm;

#[test]
fn default_setups_train_to_sane_errors() {
    let arm = arm();
    let config = MappingConfig::default();
    let trained = train_all(&arm, &config, &()).unwrap();
    assert_eq!(trained.summaries.len(), 4 * 4 + 6);
    let domain = Domain::new(&config.domain);
    let report = MappingReport::compute(&arm, &domain, &trained.maps, None).unwrap();
    // Upper bounds on the maximum error relative to each element's range (measured values are
    // about half of these; see the crate README).
    for (setup, bound) in [
        ("jt", 0.6),
        ("jt_2d", 0.15),
        ("bjinv_accurate", 0.1),
        ("bjinv_lowcost", 0.4),
        ("structured", 0.03),
    ] {
        let s = report.setup(setup).unwrap();
        assert_eq!(s.errors.len(), if setup == "structured" { 6 } else { 4 });
        for (el, e) in &s.errors {
            assert!(
                e.max_rel_error.is_finite() && e.max_rel_error < bound,
                "{setup}/{el}: {e:?}"
            );
            assert!(e.rms_error <= e.max_abs_error);
            assert_eq!(e.no_fire, 0, "{setup}/{el}");
        }
        assert!(s.holds(), "{setup}: {:?}", s.margins);
    }
    // The angle-only Jᵀ cannot do better than the radius spread of −y = −r sin θ allows: its
    // RMS error is of the order of the paper's Table 3 (0.040 0.040 0.024 0.046).
    let jt = report.setup("jt").unwrap();
    for (el, paper) in ElementId::MATRIX
        .into_iter()
        .zip([0.040, 0.040, 0.024, 0.046])
    {
        let rms = jt.errors[&el].rms_error;
        assert!(
            (rms - paper).abs() < 0.3 * paper,
            "jt/{el}: {rms} vs {paper}"
        );
    }
    // Structured maps beat the paper's B J⁻¹ setups on the rebuilt matrix.
    let structured = report.setup("structured").unwrap();
    let lowcost = report.setup("bjinv_lowcost").unwrap();
    for (m, errs) in &structured.rebuilt {
        if *m == fuzzymap_mapping::Matrix::BJinv {
            for (el, e) in errs {
                assert!(e.max_abs_error < lowcost.errors[el].max_abs_error);
            }
        }
    }
}
