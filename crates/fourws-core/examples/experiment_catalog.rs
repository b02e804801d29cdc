//! Writes the experiments catalog (`fourws_core::experiments::write_catalog_json`) for the page's
//! experiments view: `scripts/build.sh` puts it at `web/experiments-catalog.json`, beside the page,
//! so its text is not carried by the wasm the main page loads.
//!
//! ```text
//! cargo run -p fourws-core --example experiment_catalog [-- OUT.json]   (stdout without OUT)
//! ```

fn main() {
    let mut json = String::new();
    fourws_core::experiments::write_catalog_json(&mut json).expect("a String takes any text");
    match std::env::args().nth(1) {
        Some(path) => std::fs::write(&path, json).unwrap_or_else(|e| {
            eprintln!("experiment_catalog: cannot write {path}: {e}");
            std::process::exit(1);
        }),
        None => print!("{json}"),
    }
}
