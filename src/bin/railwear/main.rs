//! The `railwear` command-line binary: the calculators of [`cli`] over the library (they are not
//! part of the library, so the FMU's shared library does not carry them).

#![deny(unsafe_code)]

mod cli;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Err(message) = cli::run(&args) {
        eprintln!("error: {message}");
        std::process::exit(2);
    }
}
