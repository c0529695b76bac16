//! Numbers as `seawall check` and the recorded defaults show them to people.

/// `x` to four significant digits, without trailing zeros: `0.013`, `31.32`, `4.148e-4`.
pub fn num(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        return format!("{x:.3e}");
    }
    let decimals = (3 - magnitude).max(0) as usize;
    let text = format!("{x:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_to_four_significant_digits() {
        assert_eq!(num(0.013000000000000001), "0.013");
        assert_eq!(num(31.32091952673165), "31.32");
        assert_eq!(num(1000.0), "1000");
        assert_eq!(num(123456.0), "123456");
        assert_eq!(num(4.1476e-4), "4.148e-4");
        assert_eq!(num(-9.81), "-9.81");
        assert_eq!(num(1.3), "1.3");
        assert_eq!(num(0.0), "0");
    }
}
