// Compiles the C test logger used by the C API tests (a variadic callback cannot be written in
// stable Rust).
fn main() {
    println!("cargo:rerun-if-changed=tests/logger.c");
    cc::Build::new().file("tests/logger.c").compile("fixture_test_logger");
}
