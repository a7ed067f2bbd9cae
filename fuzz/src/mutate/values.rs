//! Interesting values: the edges of integers and floats, huge counts, and strings that break
//! paths, quoting and UTF-8 handling.

/// Numbers in the deck language (Python expressions).
pub const DECK_NUMBERS: &[&str] = &[
    "0", "-1", "1", "2", "-0.0", "1e308", "-1e308", "1e400", "float('nan')", "float('inf')",
    "-float('inf')", "10**12", "10**18", "2**63", "-2**63", "2**63-1", "2**64", "1e-300", "5e-324",
    "10**100", "0x7fffffffffffffff", "123456789012345678901234567890", "1e9", "65536", "99999",
    "True", "None", "'1'", "[]", "(-9223372036854775807-1)",
];

/// Numbers in a `.geo` file (read as text by esys-rs's own reader).
pub const GEO_NUMBERS: &[&str] = &[
    "0", "-1", "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e-300", "9223372036854775807",
    "9223372036854775808", "18446744073709551616", "1000000000000", "2147483648", "4294967296",
    "", "1e", "0x10", "+", "-", "1.2.3", "1e9", "99999999", "3", "1000000", "-0", "1e400",
];

/// Numbers in TOML.
pub const TOML_NUMBERS: &[&str] = &[
    "0", "-1", "1", "nan", "inf", "-inf", "1e308", "-1e308", "1e-300", "9223372036854775807",
    "-9223372036854775808", "1000000000000", "0.0", "-0.0", "1e9", "1_000_000_000_000", "\"1\"",
    "true", "[]", "2", "1e12", "100000000",
];

/// Counts, for arguments that size something (layers, bins, particles, steps).
pub const COUNTS: &[&str] = &[
    "0", "-1", "10**6", "10**9", "10**12", "2**31", "2**32", "2**63-1", "2**63", "2**64", "-2**63",
];

/// String contents (inside existing quotes), for names, file names and formats.
pub const STRINGS: &[&str] = &[
    "", "..", "../x", "../../../tmp/esys_fuzz_escape", "/tmp/esys_fuzz_abs", "a\\nb", "a\\rb",
    "\\\"", "\\'", "%s%s%s", "%d", "{}", "{0}", "%.99999f", "é", "€€€", "😀", "\\x00", "a/b",
    "deck.py", "in.geo", ".", "./", "CON", "x y", "$(touch pwned)", "`touch pwned`", ";touch pwned",
    "RAW_SERIES", "SUM", "RAW_WITH_ID", "position", "e_kin", "RotSphere",
];

/// Keyword-argument values in decks.
pub const KWARG_VALUES: &[&str] = &[
    "0", "-1", "1e308", "float('nan')", "float('inf')", "10**12", "2**63", "None", "True", "\"\"",
    "\"..\"", "[]", "[1, 2]", "Vec3(0, 0, 0)", "Vec3(float('nan'), 0, 0)", "[\"a\"] * 3", "{}",
    "(1,)", "\"/tmp/esys_fuzz_abs\"", "lambda: 0", "sim", "-10**12", "1e-300", "[0.0] * 100000",
];
