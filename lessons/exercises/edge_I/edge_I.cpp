// 演習: 交点の輝度 I_a と I_b (グーローシェーディング, 4.4.2 の手順 3)
// Exercise: the intensities I_a and I_b where the scanline crosses the edges (Gouraud, 4.4.2 step
// 3)
//
// 走査線 y = y_p は三角形の 2 辺 (辺 1–2 と辺 1–3) と点 a, b で交わります。頂点 1 は交わる
// 2 辺が共有する頂点です。講義の式:
// The scanline y = y_p crosses two edges of the triangle (edge 1–2 and edge 1–3) at a and b;
// vertex 1 is the vertex both crossed edges share. The lecture's formulas:
//
//     I_a = I_1 (y_p − y_2)/(y_1 − y_2) + I_2 (y_1 − y_p)/(y_1 − y_2)
//     I_b = I_1 (y_p − y_3)/(y_1 − y_3) + I_3 (y_1 − y_p)/(y_1 − y_3)
//
// ラスタライザは 2 つの重みを計算済みで渡します (どちらの辺でも同じ関数が呼ばれます。
// I_b では I_2 の代わりに I_3 が来ます):
// The rasterizer hands you the two weights, already computed (the same function serves both
// edges: for I_b it is called with I_3 in place of I_2):
//     w.w_1 = (y_p − y_2)/(y_1 − y_2)   ... I_1 の重み / the weight of I_1
//     w.w_2 = (y_1 − y_p)/(y_1 − y_2)   ... I_2 の重み / the weight of I_2
//
// 契約 / Contract: return I_a for intensities I_1, I_2 (linear RGB, each channel on its own) and
// the weights w. Phong shading calls it with the normals N_1, N_2 too (N_a, N_b).
// Grade it:  shadelab grade edge_I
#include <glm/vec3.hpp>

#include "shadelab/steps.h"

namespace student {

glm::vec3 edge_I(glm::vec3 I_1, glm::vec3 I_2, shadelab::EdgeWeights w) {
    // ここに式を書く / write the formula here
    (void)I_1, (void)I_2, (void)w;
    return glm::vec3(0.0f);
}

}  // namespace student
