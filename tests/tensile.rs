//! The tensile instability and Monaghan's (2000) artificial stress against it: the
//! expanding patch of `seawall validate stability`'s study 7
//! (`seawall_validate::stability::tensile`) clumps without the artificial stress and not with it.

use seawall_validate::stability::tensile::patch_clumping;

#[test]
fn particles_under_tension_clump_without_the_artificial_stress_and_not_with_it() {
    let (_, plain, plain_min) = patch_clumping(&[]).unwrap();
    let (_, stress, stress_min) = patch_clumping(&["artificial_stress={}".into()]).unwrap();
    // Measured (2026-12-14): without, up to 7.6 % clumped and pairs 0.02 dp apart; with,
    // at most 0.2 % and no pair closer than 0.46 dp.
    assert!(
        plain > 0.03 && plain_min < 0.25,
        "without the artificial stress the particles should pair up: {plain} of them have a \
         neighbour closer than dp / 2 (min distance {plain_min} dp)"
    );
    assert!(
        stress < 0.01 && stress_min > 0.35,
        "with the artificial stress the particles should keep apart: {stress} of them have a \
         neighbour closer than dp / 2 (min distance {stress_min} dp)"
    );
}
