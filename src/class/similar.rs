//! Submissions whose shader code is nearly the same, for a teacher to
//! look at: a list with a similarity, never a verdict. The code of the
//! eight course files is cut into tokens with its comments and spaces
//! left out and every name that is not GLSL's own (a keyword, a type, a
//! built-in function or `gl_` variable) made one token, so renaming
//! variables, reindenting and rewording comments change nothing; two
//! submissions are compared by the share of their runs of
//! [`SHINGLE`] tokens they have in common (Jaccard's index of the two
//! sets of runs). Code that both kept from the course's skeleton counts
//! as the same: two skeletons barely started are nearly the same code.

use lueur_gl::renderer::course::COURSE_FILES;

/// Tokens in a run: long enough that a run is a statement or two, short
/// enough that one changed line changes few runs.
pub const SHINGLE: usize = 8;

/// The similarity from which a pair is listed.
pub const LISTED_FROM: f64 = 0.9;

/// GLSL's own words, kept as they are; every other name is one token.
const GLSL_WORDS: &[&str] = &[
    "attribute",
    "const",
    "uniform",
    "varying",
    "buffer",
    "shared",
    "layout",
    "centroid",
    "flat",
    "smooth",
    "noperspective",
    "patch",
    "sample",
    "break",
    "continue",
    "do",
    "for",
    "while",
    "switch",
    "case",
    "default",
    "if",
    "else",
    "in",
    "out",
    "inout",
    "float",
    "double",
    "int",
    "uint",
    "void",
    "bool",
    "true",
    "false",
    "invariant",
    "precise",
    "discard",
    "return",
    "struct",
    "mat2",
    "mat3",
    "mat4",
    "mat2x2",
    "mat2x3",
    "mat2x4",
    "mat3x2",
    "mat3x3",
    "mat3x4",
    "mat4x2",
    "mat4x3",
    "mat4x4",
    "vec2",
    "vec3",
    "vec4",
    "ivec2",
    "ivec3",
    "ivec4",
    "uvec2",
    "uvec3",
    "uvec4",
    "bvec2",
    "bvec3",
    "bvec4",
    "dvec2",
    "dvec3",
    "dvec4",
    "sampler1D",
    "sampler2D",
    "sampler3D",
    "samplerCube",
    "sampler2DShadow",
    "sampler2DArray",
    "precision",
    "highp",
    "mediump",
    "lowp",
    "std140",
    "location",
    "binding",
    "version",
    "core",
    "define",
    "ifdef",
    "ifndef",
    "endif",
    "triangles",
    "quads",
    "isolines",
    "equal_spacing",
    "fractional_even_spacing",
    "fractional_odd_spacing",
    "cw",
    "ccw",
    "vertices",
    "radians",
    "degrees",
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "pow",
    "exp",
    "log",
    "exp2",
    "log2",
    "sqrt",
    "inversesqrt",
    "abs",
    "sign",
    "floor",
    "ceil",
    "fract",
    "mod",
    "min",
    "max",
    "clamp",
    "mix",
    "step",
    "smoothstep",
    "length",
    "distance",
    "dot",
    "cross",
    "normalize",
    "faceforward",
    "reflect",
    "refract",
    "transpose",
    "inverse",
    "determinant",
    "texture",
    "textureLod",
    "texelFetch",
    "textureSize",
    "lessThan",
    "greaterThan",
    "equal",
    "notEqual",
    "any",
    "all",
    "not",
    "round",
    "trunc",
];

/// Operators of more than one character, longest first.
const OPERATORS: &[&str] = &[
    "<<=", ">>=", "++", "--", "<=", ">=", "==", "!=", "&&", "||", "^^", "+=", "-=", "*=", "/=",
    "%=", "&=", "|=", "^=", "<<", ">>",
];

/// The tokens of GLSL `text`: comments and spaces left out, names
/// other than GLSL's own made `$`.
pub fn tokens(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            i += 2;
            while i < chars.len() && !(chars[i] == '*' && chars.get(i + 1) == Some(&'/')) {
                i += 1;
            }
            i += 2;
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            let own = word.starts_with("gl_") || GLSL_WORDS.contains(&word.as_str());
            out.push(if own { word } else { "$".into() });
        } else if c.is_ascii_digit() || (c == '.' && next.is_some_and(|n| n.is_ascii_digit())) {
            let start = i;
            while i < chars.len() {
                let d = chars[i];
                let exponent_sign =
                    matches!(d, '+' | '-') && matches!(chars[i - 1], 'e' | 'E') && i > start;
                if d.is_ascii_alphanumeric() || d == '.' || exponent_sign {
                    i += 1;
                } else {
                    break;
                }
            }
            out.push(chars[start..i].iter().collect());
        } else {
            let rest: String = chars[i..(i + 3).min(chars.len())].iter().collect();
            let op = OPERATORS.iter().find(|op| rest.starts_with(**op));
            let len = op.map_or(1, |op| op.len());
            out.push(chars[i..i + len].iter().collect());
            i += len;
        }
    }
    out
}

/// The runs of a submission's code, hashed, sorted and without repeats.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Fingerprint(Vec<u64>);

/// FNV-1a: stable from run to run and machine to machine, which the
/// pairs listed must be.
fn hash(run: &[String]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for t in run {
        for b in t.bytes().chain([0x1f]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

impl Fingerprint {
    /// The fingerprint of the course files among `files` (name, bytes),
    /// found in any letter case, in the course's order.
    pub fn of(files: &[(String, Vec<u8>)]) -> Self {
        let mut all = Vec::new();
        for course in COURSE_FILES {
            if let Some((_, bytes)) = files.iter().find(|(n, _)| n.to_lowercase() == course) {
                all.extend(tokens(&String::from_utf8_lossy(bytes)));
                all.push("§".to_string());
            }
        }
        let mut runs: Vec<u64> = if all.len() < SHINGLE {
            vec![hash(&all)]
        } else {
            all.windows(SHINGLE).map(hash).collect()
        };
        if all.iter().all(|t| t == "§") {
            runs.clear();
        }
        runs.sort_unstable();
        runs.dedup();
        Self(runs)
    }

    /// The share of runs two fingerprints have in common: 1 for the same
    /// code, 0 for nothing in common or no code.
    pub fn similarity(&self, other: &Self) -> f64 {
        let (a, b) = (&self.0, &other.0);
        if a.is_empty() || b.is_empty() {
            return 0.0;
        }
        let (mut i, mut j, mut common) = (0, 0, 0usize);
        while i < a.len() && j < b.len() {
            match a[i].cmp(&b[j]) {
                std::cmp::Ordering::Less => i += 1,
                std::cmp::Ordering::Greater => j += 1,
                std::cmp::Ordering::Equal => {
                    common += 1;
                    i += 1;
                    j += 1;
                }
            }
        }
        common as f64 / (a.len() + b.len() - common) as f64
    }
}

/// Two students whose code is nearly the same.
#[derive(Clone, Debug, PartialEq)]
pub struct Pair {
    /// The first, by identifier.
    pub a: String,
    /// The second.
    pub b: String,
    /// Their similarity, 0 to 1.
    pub similarity: f64,
}

/// The pairs of `students` (identifier, fingerprint) at least
/// [`LISTED_FROM`] similar, the most similar first, then by identifiers.
pub fn similar_pairs(students: &[(String, Fingerprint)]) -> Vec<Pair> {
    let mut pairs = Vec::new();
    for (i, (a, fa)) in students.iter().enumerate() {
        for (b, fb) in &students[i + 1..] {
            let similarity = fa.similarity(fb);
            if similarity >= LISTED_FROM {
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                pairs.push(Pair {
                    a: a.clone(),
                    b: b.clone(),
                    similarity,
                });
            }
        }
    }
    pairs.sort_by(|x, y| {
        y.similarity
            .total_cmp(&x.similarity)
            .then_with(|| x.a.cmp(&y.a))
            .then_with(|| x.b.cmp(&y.b))
    });
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_spaces_and_names_are_set_aside() {
        assert_eq!(
            tokens(
                "vec3 N = normalize(normale); // unit\n/* x */ if (a <= 1.5e-3) N += gl_Position.xyz;"
            ),
            [
                "vec3",
                "$",
                "=",
                "normalize",
                "(",
                "$",
                ")",
                ";",
                "if",
                "(",
                "$",
                "<=",
                "1.5e-3",
                ")",
                "$",
                "+=",
                "gl_Position",
                ".",
                "$",
                ";"
            ]
        );
        assert_eq!(tokens("#version 410\n"), ["#", "version", "410"]);
        assert_eq!(tokens("/* never closed"), Vec::<String>::new());
    }

    fn files(phong: &str) -> Vec<(String, Vec<u8>)> {
        vec![
            ("Phong.fragments.glsl".into(), phong.as_bytes().to_vec()),
            ("notes.txt".into(), b"not code".to_vec()),
        ]
    }

    const CODE: &str = "#version 410\nuniform vec4 couleur;\nout vec4 FragColor;\n\
        void main()\n{\n    vec3 N = normalize(gl_FragCoord.xyz);\n    float d = max(dot(N, vec3(0.0, 0.0, 1.0)), 0.0);\n\
        FragColor = couleur * d;\n    if (d < 0.5) discard;\n}\n";

    #[test]
    fn renamed_and_reformatted_code_is_the_same_and_other_code_is_not() {
        let a = Fingerprint::of(&files(CODE));
        let renamed = CODE
            .replace("couleur", "color")
            .replace("float d ", "float intensite ")
            .replace("* d;", "* intensite;")
            .replace("    ", "\t")
            .replace("void main()", "// mine\nvoid main()");
        let b = Fingerprint::of(&files(&renamed));
        assert_eq!(a.similarity(&b), 1.0);
        let changed = CODE.replace("max(dot(N, vec3(0.0, 0.0, 1.0)), 0.0)", "abs(N.z)");
        let c = Fingerprint::of(&files(&changed));
        let s = a.similarity(&c);
        assert!(s > 0.2 && s < LISTED_FROM, "{s}");
        let none = Fingerprint::of(&[]);
        assert_eq!(none.similarity(&a), 0.0);
        assert_eq!(none.similarity(&none), 0.0);

        let pairs = similar_pairs(&[
            ("zoe".into(), a.clone()),
            ("ada".into(), c),
            ("bob".into(), b),
            ("eve".into(), none),
        ]);
        assert_eq!(
            pairs,
            [Pair {
                a: "bob".into(),
                b: "zoe".into(),
                similarity: 1.0
            }]
        );
    }
}
