// 演習: 走査線と辺の交点 x_a, x_b (4.4.2 の手順 3)
// Exercise: where the scanline crosses the edges, x_a and x_b (4.4.2 step 3)
//
// 走査線 y = y_p は辺 1–2 と点 a で交わります (辺 1–3 とは点 b で。同じ関数が使われます)。
// The scanline y = y_p crosses edge 1–2 at a (and edge 1–3 at b: the same functions serve):
//
//   1. 重み / the weights:   w_1 = (y_p − y_2)/(y_1 − y_2),   w_2 = (y_1 − y_p)/(y_1 − y_2)
//   2. 交点 / the crossing:   x_a = x_1 · w_1 + x_2 · w_2
//
// y_p が y_1 なら a は頂点 1 (w_1 = 1)、y_2 なら頂点 2 (w_2 = 1) です。w_1 + w_2 = 1。
// At y_p = y_1 the crossing is vertex 1 (w_1 = 1), at y_p = y_2 vertex 2 (w_2 = 1); w_1 + w_2 = 1.
// ラスタライザは y_1 ≠ y_2 のときだけ呼びます / the rasterizer calls it only with y_1 ≠ y_2.
// Grade it:  shadelab grade edge_x
#include "shadelab/steps.h"

namespace student {

shadelab::EdgeWeights edge_weights(float y_1, float y_2, float y_p) {
    // ここに式を書く / write the formulas here
    (void)y_1, (void)y_2, (void)y_p;
    return {0.0f, 0.0f};
}

float edge_x(float x_1, float x_2, shadelab::EdgeWeights w) {
    // ここに式を書く / write the formula here
    (void)x_1, (void)x_2, (void)w;
    return 0.0f;
}

}  // namespace student
