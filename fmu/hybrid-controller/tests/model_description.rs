//! The checked-in modelDescription/HybridController.xml is what the variable table generates
//! (`cargo xtask fmu --bless` rewrites it after a deliberate interface change).

#[test]
fn checked_in_model_description_is_current() {
    let golden = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/HybridController.xml"
    );
    fmi2_slave::golden::assert_model_description::<hybrid_controller::HybridController>(golden);
}
