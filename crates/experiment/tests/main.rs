//! Integration tests of fuzzymap-experiment (one binary, STYLE.md convention 10).

mod error_location;
mod issue_10_inputs;
mod issue_11_budgets;
mod issue_11_ignored_settings;
mod issue_14_chain_schema;
mod load;
mod mapping_section;
mod overrides;
mod robustness;
mod tables;
