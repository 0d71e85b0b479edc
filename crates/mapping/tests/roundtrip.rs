//! Reported errors are what the written `.fis` files really do.

use fuzzymap_mapping::{train_setups, Domain, MapSet, MappingConfig, MappingReport};

use crate::common::arm;

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("fuzzymap-mapping-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn errors_and_margins_equal_those_of_the_written_files() {
    let arm = arm();
    let mut config = MappingConfig::default();
    for s in [
        &mut config.jt,
        &mut config.bjinv_accurate,
        &mut config.bjinv_lowcost,
        &mut config.structured,
    ] {
        s.epochs = 20;
    }
    let names = ["jt", "bjinv_accurate", "bjinv_lowcost", "structured"];
    let trained = train_setups(&arm, &config, &names, &()).unwrap();
    let domain = Domain::new(&config.domain);
    let report = MappingReport::compute(&arm, &domain, &trained.maps, None).unwrap();

    let dir = temp_dir("roundtrip");
    trained.maps.write_dir(&dir).unwrap();
    for n in names {
        assert!(dir.join(n).is_dir());
    }
    assert!(dir.join("structured/kt21.fis").is_file());
    assert!(dir.join("bjinv_lowcost/22.fis").is_file());
    let loaded = MapSet::load_dir(&dir).unwrap();
    assert_eq!(loaded.setups.len(), 4);
    let again = MappingReport::compute(&arm, &domain, &loaded, None).unwrap();
    // Bit for bit: write_fis writes shortest round-trip numbers.
    assert_eq!(report.to_json(), again.to_json());
    assert_eq!(report.details_json(), again.details_json());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn loading_reports_missing_maps_and_empty_directories() {
    let arm = arm();
    let mut config = MappingConfig::default();
    config.jt.epochs = 2;
    let trained = train_setups(&arm, &config, &["jt"], &()).unwrap();
    let dir = temp_dir("missing");
    trained.maps.write_dir(&dir).unwrap();
    std::fs::remove_file(dir.join("jt/21.fis")).unwrap();
    let err = MapSet::load_dir(&dir).unwrap_err().to_string();
    assert!(err.contains("21"), "{err}");
    let empty = temp_dir("empty");
    std::fs::create_dir_all(empty.join("other")).unwrap();
    let err = MapSet::load_dir(&empty).unwrap_err().to_string();
    assert!(err.contains("no map set"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&empty);
}
