//! Builds the C logger shim: FMI 2.0's logger callback is variadic, which stable Rust can call
//! but not define.
fn main() {
    println!("cargo:rerun-if-changed=csrc/logger_shim.c");
    cc::Build::new().file("csrc/logger_shim.c").warnings(true).compile("cosim_logger_shim");
}
