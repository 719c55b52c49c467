//! What a figure file says about itself (`Provenance`: the program and the parameters as
//! JSON), shared by the figure writer and the PNG, SVG, PDF and TikZ back ends below it.

use super::png::PARAMS_KEY;

/// The program and version, as written into every figure.
pub fn software() -> String {
    format!("eulerlab {}", env!("CARGO_PKG_VERSION"))
}

/// What a figure file says about itself: the program, and the parameters as JSON.
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    pub software: String,
    pub params: String,
}

impl Provenance {
    /// A provenance for tests, with these parameters.
    #[cfg(test)]
    pub fn for_tests(params: &str) -> Provenance {
        Provenance {
            software: "eulerlab test".into(),
            params: params.into(),
        }
    }

    /// As PNG tEXt chunks.
    pub fn text_chunks(&self) -> [(&'static str, String); 2] {
        [
            ("Software", self.software.clone()),
            (PARAMS_KEY, self.params.clone()),
        ]
    }
}
