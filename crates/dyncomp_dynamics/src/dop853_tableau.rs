//! Coefficients of the Dormand-Prince order-8 Runge-Kutta method with embedded order-5 and
//! order-3 error estimates and its order-7 continuous extension.
//!
//! Source: the published coefficients of Prince & Dormand, "High order embedded Runge-Kutta
//! formulae", J. Comput. Appl. Math. 7 (1981) 67-75 (the 13-stage 8(7) family from which the
//! 12-stage order-8 formula with 5th/3rd-order estimators is derived), as tabulated in
//! Hairer, Norsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed. (Springer
//! 1993), sec. II.5 (the method) and sec. II.6 (dense output). The numbers are facts; they
//! are checked independently of their transcription by
//! * the order conditions in this file's tests (row sums, the quadrature conditions of
//!   orders 1..8, tree conditions up to order 8, the embedded estimators' orders, the
//!   dense-output interpolation conditions) to 1e-15 or better, and
//! * `tests/test_dop853_tableau.py`, which parses this file and compares every number with
//!   `scipy.integrate._ivp.dop853_coefficients`.
//!
//! Stage indices are 0-based: stages 0..=11 form the step, row 12 of [`STAGE_MATRIX`] holds
//! the order-8 weights b_j (stage 12 is f(t + h, y_new), the first stage of the next step),
//! stages 13..=15 are the three extra stages of the dense output.

#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

/// Nodes c_i, i = 0..=15.
pub const NODES: [f64; 16] = [
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];

/// Runge-Kutta matrix a_ij (row 12 = the order-8 weights b_j).
pub const STAGE_MATRIX: [[f64; 16]; 16] = [
    [
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ],
    [
        5.26001519587677318785587544488e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        1.97250569845378994544595329183e-2,
        5.91751709536136983633785987549e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.95875854768068491816892993775e-2,
        0.0,
        8.87627564304205475450678981324e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.41365134159266685502369798665e-1,
        0.0,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7037037037037037037037037037e-2,
        0.0,
        0.0,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.7109375e-2,
        0.0,
        0.0,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.70920001185047927108779319836e-2,
        0.0,
        0.0,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        6.24110958716075717114429577812e-1,
        0.0,
        0.0,
        -3.36089262944694129406857109825,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        4.77662536438264365890433908527e-1,
        0.0,
        0.0,
        -2.48811461997166764192642586468,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        -9.3714243008598732571704021658e-1,
        0.0,
        0.0,
        5.18637242884406370830023853209,
        1.09143734899672957818500254654,
        -8.14978701074692612513997267357,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762,
        -3.0467644718982195003823669022,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        2.27331014751653820792359768449,
        0.0,
        0.0,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674,
        -8.87285693353062954433549289258,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        5.42937341165687622380535766363e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        4.45031289275240888144113950566,
        1.89151789931450038304281599044,
        -5.8012039600105847814672114227,
        3.1116436695781989440891606237e-1,
        -1.52160949662516078556178806805e-1,
        2.01365400804030348374776537501e-1,
        4.47106157277725905176885569043e-2,
        0.0,
        0.0,
        0.0,
        0.0,
    ],
    [
        5.61675022830479523392909219681e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        2.53500210216624811088794765333e-1,
        -2.46239037470802489917441475441e-1,
        -1.24191423263816360469010140626e-1,
        1.5329179827876569731206322685e-1,
        8.20105229563468988491666602057e-3,
        7.56789766054569976138603589584e-3,
        -8.298e-3,
        0.0,
        0.0,
        0.0,
    ],
    [
        3.18346481635021405060768473261e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        2.83009096723667755288322961402e-2,
        5.35419883074385676223797384372e-2,
        -5.49237485713909884646569340306e-2,
        0.0,
        0.0,
        -1.08347328697249322858509316994e-4,
        3.82571090835658412954920192323e-4,
        -3.40465008687404560802977114492e-4,
        1.41312443674632500278074618366e-1,
        0.0,
        0.0,
    ],
    [
        -4.28896301583791923408573538692e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        -4.69762141536116384314449447206,
        7.68342119606259904184240953878,
        4.06898981839711007970213554331,
        3.56727187455281109270669543021e-1,
        0.0,
        0.0,
        0.0,
        -1.39902416515901462129418009734e-3,
        2.9475147891527723389556272149,
        -9.15095847217987001081870187138,
        0.0,
    ],
];

/// Weights of the embedded order-3 solution (stages 0..=11); its error estimate is
/// sum_j (b_j - w_j) k_j.
pub const WEIGHTS_ORDER3: [f64; 12] = [
    0.244094488188976377952755905512,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.733846688281611857341361741547,
    0.0,
    0.0,
    0.220588235294117647058823529412e-1,
];

/// Weights b_j - b5_j of the order-5 error estimate (b5 = the embedded order-5 weights),
/// stages 0..=11.
pub const ERROR_WEIGHTS_ORDER5: [f64; 12] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e+1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e+1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];

/// Dense-output weights: row m gives the coefficient h * sum_j w_mj k_j of the basis
/// polynomial q_(m+3)(s) of the order-7 interpolant (see `Dop853::dense_at`), stages 0..=15.
pub const DENSE_WEIGHTS: [[f64; 16]; 4] = [
    [
        -0.84289382761090128651353491142e+1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.56671495351937776962531783590,
        -0.30689499459498916912797304727e+1,
        0.23846676565120698287728149680e+1,
        0.21170345824450282767155149946e+1,
        -0.87139158377797299206789907490,
        0.22404374302607882758541771650e+1,
        0.63157877876946881815570249290,
        -0.88990336451333310820698117400e-1,
        0.18148505520854727256656404962e+2,
        -0.91946323924783554000451984436e+1,
        -0.44360363875948939664310572000e+1,
    ],
    [
        0.10427508642579134603413151009e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.24228349177525818288430175319e+3,
        0.16520045171727028198505394887e+3,
        -0.37454675472269020279518312152e+3,
        -0.22113666853125306036270938578e+2,
        0.77334326684722638389603898808e+1,
        -0.30674084731089398182061213626e+2,
        -0.93321305264302278729567221706e+1,
        0.15697238121770843886131091075e+2,
        -0.31139403219565177677282850411e+2,
        -0.93529243588444783865713862664e+1,
        0.35816841486394083752465898540e+2,
    ],
    [
        0.19985053242002433820987653617e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.38703730874935176555105901742e+3,
        -0.18917813819516756882830838328e+3,
        0.52780815920542364900561016686e+3,
        -0.11573902539959630126141871134e+2,
        0.68812326946963000169666922661e+1,
        -0.10006050966910838403183860980e+1,
        0.77771377980534432092869265740,
        -0.27782057523535084065932004339e+1,
        -0.60196695231264120758267380846e+2,
        0.84320405506677161018159903784e+2,
        0.11992291136182789328035130030e+2,
    ],
    [
        -0.25693933462703749003312586129e+2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.15418974869023643374053993627e+3,
        -0.23152937917604549567536039109e+3,
        0.35763911791061412378285349910e+3,
        0.93405324183624310003907691704e+2,
        -0.37458323136451633156875139351e+2,
        0.10409964950896230045147246184e+3,
        0.29840293426660503123344363579e+2,
        -0.43533456590011143754432175058e+2,
        0.96324553959188282948394950600e+2,
        -0.39177261675615439165231486172e+2,
        -0.14972683625798562581422125276e+3,
    ],
];

/// Order conditions of the tableau (Butcher's conditions, HNW II.2, table 2.2; dense output
/// II.6): checks of the numbers that do not depend on how they were obtained.
#[cfg(test)]
mod tests {
    use super::*;

    const B: [f64; 16] = STAGE_MATRIX[12];

    /// sum_i u_i v_i, with the products and the sum rounded once each (fma keeps the
    /// rounding of the check far below its tolerance).
    fn dot(u: &[f64], v: &[f64]) -> f64 {
        let (mut hi, mut lo) = (0.0_f64, 0.0_f64);
        for (a, b) in u.iter().zip(v) {
            let p = a * b;
            let p_err = a.mul_add(*b, -p);
            let s = hi + p;
            let bb = s - hi;
            lo += (hi - (s - bb)) + (p - bb) + p_err;
            hi = s;
        }
        hi + lo
    }

    /// A v for the full 16x16 matrix.
    fn a_times(v: &[f64; 16]) -> [f64; 16] {
        std::array::from_fn(|i| dot(&STAGE_MATRIX[i], v))
    }

    fn c_pow(k: i32) -> [f64; 16] {
        std::array::from_fn(|i| NODES[i].powi(k))
    }

    /// sum_i |u_i v_i|: the size of the terms of `dot(u, v)`.
    fn mag(u: &[f64], v: &[f64]) -> f64 {
        u.iter().zip(v).map(|(a, b)| (a * b).abs()).sum()
    }

    /// Asserts |got - want| <= 1e-15 * max(1, size): 1e-15 absolute where the terms are of
    /// order one; where they are larger, storing each ~30-digit coefficient in f64 already
    /// moves the sum by up to 1.1e-16 * size, so the bound scales with it.
    fn check(name: &str, got: f64, want: f64, size: f64, worst: &mut f64) {
        let err = (got - want).abs();
        let tol = 1e-15 * size.max(1.0);
        *worst = f64::max(*worst, err / size.max(1.0));
        assert!(
            err <= tol,
            "{name}: {got:e} vs {want:e} (error {err:e} > {tol:e})"
        );
    }

    #[test]
    fn row_sums_equal_the_nodes() {
        let mut worst = 0.0;
        for i in 1..16 {
            let sum = dot(&STAGE_MATRIX[i], &[1.0; 16]);
            check(
                &format!("row {i}"),
                sum,
                NODES[i],
                mag(&STAGE_MATRIX[i], &[1.0; 16]),
                &mut worst,
            );
            // Explicit method: a_ij = 0 for j >= i.
            assert!(
                STAGE_MATRIX[i][i..].iter().all(|&a| a == 0.0),
                "row {i} not explicit"
            );
        }
        println!("row sums vs c_i: max error {worst:.1e} (relative to max(1, sum|a_ij|))");
    }

    #[test]
    fn order_8_conditions_of_the_main_weights() {
        let mut worst = 0.0;
        // Quadrature conditions (bushy trees): sum b_i c_i^(k-1) = 1/k, k = 1..8.
        for k in 1..=8 {
            let ck = c_pow(k - 1);
            let got = dot(&B, &ck);
            check(
                &format!("quadrature k={k}"),
                got,
                1.0 / k as f64,
                mag(&B, &ck),
                &mut worst,
            );
        }
        let c = c_pow(1);
        let ac = a_times(&c);
        let bc: [f64; 16] = std::array::from_fn(|i| B[i] * NODES[i]);
        let bc5: [f64; 16] = std::array::from_fn(|i| B[i] * NODES[i].powi(5));
        // Tree conditions sum b Phi(t) = 1/gamma(t).
        let mut tall = c;
        for _ in 0..6 {
            tall = a_times(&tall);
        }
        let (ac2, aac, ac6) = (a_times(&c_pow(2)), a_times(&ac), a_times(&c_pow(6)));
        let trees: [(&str, &[f64; 16], &[f64; 16], f64); 7] = [
            ("b.Ac (order 3)", &B, &ac, 1.0 / 6.0),
            ("b.c*Ac (order 4)", &bc, &ac, 1.0 / 8.0),
            ("b.Ac^2 (order 4)", &B, &ac2, 1.0 / 12.0),
            ("b.AAc (order 4)", &B, &aac, 1.0 / 24.0),
            ("b.Ac^6 (order 8)", &B, &ac6, 1.0 / 56.0),
            ("b.c^5*Ac (order 8)", &bc5, &ac, 1.0 / 16.0),
            ("b.A^6c (order 8)", &B, &tall, 1.0 / 40320.0),
        ];
        for (name, u, v, want) in trees {
            check(name, dot(u, v), want, mag(u, v), &mut worst);
        }
        println!("order-8 conditions (8 quadrature, 7 trees): max error {worst:.1e}");
    }

    #[test]
    fn embedded_estimators_have_orders_5_and_3() {
        let mut worst = 0.0;
        let mut e = [0.0; 16];
        e[..12].copy_from_slice(&ERROR_WEIGHTS_ORDER5);
        // b - b5 annihilates every condition of order <= 5.
        for k in 1..=5 {
            let ck = c_pow(k - 1);
            check(
                &format!("e5 quadrature k={k}"),
                dot(&e, &ck),
                0.0,
                mag(&e, &ck),
                &mut worst,
            );
        }
        let ac = a_times(&c_pow(1));
        let ec: [f64; 16] = std::array::from_fn(|i| e[i] * NODES[i]);
        let aac = a_times(&ac);
        check("e5.Ac", dot(&e, &ac), 0.0, mag(&e, &ac), &mut worst);
        check("e5.AAc", dot(&e, &aac), 0.0, mag(&e, &aac), &mut worst);
        check("e5.c*Ac", dot(&ec, &ac), 0.0, mag(&ec, &ac), &mut worst);
        // ... and not the order-6 quadrature condition (else it would not estimate an error).
        let e6 = dot(&e, &c_pow(5));
        assert!(e6.abs() > 1e-6, "order-5 estimator is of order 6: {e6:e}");
        // The order-3 solution w: sum w = 1, w.c = 1/2, w.c^2 = 1/3, w.Ac = 1/6.
        let mut w = [0.0; 16];
        w[..12].copy_from_slice(&WEIGHTS_ORDER3);
        for k in 1..=3 {
            let ck = c_pow(k - 1);
            let got = dot(&w, &ck);
            check(
                &format!("w3 quadrature k={k}"),
                got,
                1.0 / k as f64,
                mag(&w, &ck),
                &mut worst,
            );
        }
        check("w3.Ac", dot(&w, &ac), 1.0 / 6.0, mag(&w, &ac), &mut worst);
        println!("embedded order-5/order-3 conditions: max error {worst:.1e} (e5.c^5 = {e6:.3e})");
    }

    /// The interpolant y_old + h sum_j b_j(s) k_j (basis of `Dop853::dense_at`) satisfies
    /// sum_j b_j(s) c_j^(k-1) = s^k / k for k = 1..7 at every s (order 7, HNW II.6).
    #[test]
    fn dense_output_weights_have_order_7() {
        let mut worst = 0.0;
        for s in [0.1_f64, 0.3, 0.5, 0.77, 0.95] {
            let u = 1.0 - s;
            let q = [
                s,
                s * u,
                s * s * u,
                s * s * u * u,
                s.powi(3) * u * u,
                s.powi(3) * u.powi(3),
                s.powi(4) * u.powi(3),
            ];
            let bs: [f64; 16] = std::array::from_fn(|j| {
                let (d0, d12) = (f64::from(u8::from(j == 0)), f64::from(u8::from(j == 12)));
                let mut v = q[0] * B[j] + q[1] * (d0 - B[j]) + q[2] * (2.0 * B[j] - d0 - d12);
                for m in 0..4 {
                    v += q[3 + m] * DENSE_WEIGHTS[m][j];
                }
                v
            });
            for k in 1..=7 {
                let want = s.powi(k) / k as f64;
                let ck = c_pow(k - 1);
                let (got, size) = (dot(&bs, &ck), mag(&bs, &ck));
                check(&format!("dense s={s} k={k}"), got, want, size, &mut worst);
            }
        }
        println!("dense-output quadrature conditions k = 1..7: max error {worst:.1e}");
    }
}
