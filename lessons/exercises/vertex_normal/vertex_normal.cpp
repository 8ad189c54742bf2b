// 演習: 頂点法線の平均 (グーローシェーディング, 4.4.2 の手順 1)
// Exercise: averaging the vertex normal (Gouraud shading, 4.4.2 step 1)
//
// 頂点を共有する m 枚の面の単位法線 N_1 … N_m を平均します。講義の式:
// Average the unit normals N_1 … N_m of the m faces that share the vertex. The lecture's formula:
//
//     N_v = (Σ_{i=1..m} N_i) / m
//
// N_v そのもの (単位ベクトルにする前) を返します。正規化はラスタライザが後で行います。
// m = 0 (面がない) のときは (0, 0, 0) を返します (0 で割ってはいけません)。
// Return N_v itself (before it is made a unit vector: the rasterizer normalises it next).
// For m = 0 (no faces) return (0, 0, 0): never divide by 0.
//
// 契約 / Contract: N_i.size() is m; N_i[0] … N_i[m − 1] are unit vectors.
// Grade it:  shadelab grade vertex_normal
#include <span>

#include <glm/vec3.hpp>

namespace student {

glm::vec3 vertex_normal(std::span<const glm::vec3> N_i) {
    // ここに式を書く / write the formula here
    (void)N_i;
    return glm::vec3(0.0f);
}

}  // namespace student
