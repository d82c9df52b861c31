//! `cosim-master`: see `cosim-master --help`.
fn main() {
    std::process::exit(cosim_master::cli::main_with_args(std::env::args_os()));
}
