// Random parameters of a question: drawn from its seed and the attempt number (attempt 0 is
// the question as written), rounded to what a student can type back, so that a student can
// practise on new numbers.
#include <algorithm>
#include <cmath>

#include "question_internal.h"
#include "shadelab/error.h"
#include "shadelab/random.h"

namespace shadelab::course {

namespace {

using Rng = SplitMix64;

// Rounded to what a student can type back: 2 decimals (angles: whole degrees).
float round_to(float v, float step) {
    return std::round(v / step) * step;
}

}  // namespace

void draw_random(QuestionInstance& q, const Lesson& lesson, const std::string& place) {
    const RandomSpec& r = *q.question.random;
    Rng rng{r.seed ^ (q.attempt * 0xD1B54A32D192ED03ull)};
    Scene& s = q.state.scene;
    std::vector<std::string> drawn, drawn_ja;  // the same values, in English and Japanese
    auto said = [&](const std::string& en, const std::string& ja) {
        drawn.push_back(en);
        drawn_ja.push_back(ja);
    };
    if (r.n) {
        const float n = std::round(rng.uniform((*r.n)[0], (*r.n)[1] + 0.999f) - 0.4995f);
        for (Material& m : s.materials) m.n = std::clamp(n, (*r.n)[0], (*r.n)[1]);
        said("n = " + format_exponent(s.materials[0].n),
             "n = " + format_exponent(s.materials[0].n));
    }
    if (r.K_d) {
        const float k = round_to(rng.uniform((*r.K_d)[0], (*r.K_d)[1]), 0.01f);
        for (Material& m : s.materials) m.K_d = glm::vec3(k);
        said("K_d = " + num(k, 2), "K_d = " + num(k, 2));
    }
    if (r.L_p && !s.lights.empty()) {
        const float l = round_to(rng.uniform((*r.L_p)[0], (*r.L_p)[1]), 0.01f);
        s.lights[0].L_p = glm::vec3(l);
        said("L_p = " + num(l, 2), "L_p = " + num(l, 2));
    }
    if (r.light_position && !s.lights.empty()) {
        glm::vec3 p;
        for (int i = 0; i < 3; ++i)
            p[i] =
                round_to(rng.uniform((*r.light_position)[0][i], (*r.light_position)[1][i]), 0.1f);
        s.lights[0].position = p;
        s.lights[0].type = LightType::Point;
        said("light at " + vec_text(p), "光源の位置 " + vec_text(p));
    }
    auto angle = [&](const std::optional<std::array<float, 2>>& range, float& out,
                     const char* name) {
        if (!range) return;
        out = std::round(rng.uniform((*range)[0], (*range)[1]));
        said(std::string(name) + " = " + num(out, 0) + "°",
             std::string(name) + " = " + num(out, 0) + "°");
    };
    angle(r.theta, q.question.theta, "θ");
    angle(r.alpha, q.question.alpha, "α");
    angle(r.beta, q.question.beta, "β");
    (void)lesson;
    if (r.triangle_object) {
        Object& o = s.objects[*r.triangle_object];
        const Triangle tri = o.mesh.triangles[0];
        const Step& step = lesson.steps[q.step];
        Scene candidate = s;
        bool covered = false;
        for (int attempt = 0; attempt < 64 && !covered; ++attempt) {
            for (int v = 0; v < 3; ++v)
                for (int i = 0; i < 3; ++i)
                    candidate.objects[*r.triangle_object].mesh.positions[tri[std::size_t(v)]][i] =
                        round_to(rng.uniform(r.triangle_box[0][i], r.triangle_box[1][i]), 0.05f);
            if (!step.target) break;
            StepState st = q.state;
            st.scene = candidate;
            try {
                const Rendered probe = render_state(st);
                (void)find_step(probe.trace, *step.target, place);
                covered = true;
            } catch (const InputError&) {
            }
        }
        if (step.target && !covered)
            throw InputError(ErrorCode::BadReference, place,
                             "no random triangle in the box covers the step's target in 64 "
                             "draws; widen \"random\"/\"triangle\" or move the target");
        s = candidate;
        std::string v;
        for (int k = 0; k < 3; ++k)
            v += (k ? ", " : "") +
                 vec_text(s.objects[*r.triangle_object].mesh.positions[tri[std::size_t(k)]]);
        said("triangle " + v, "三角形の頂点 " + v);
    }
    for (std::size_t i = 0; i < drawn.size(); ++i) {
        q.drawn += (i ? ", " : "") + drawn[i];
        q.drawn_ja += (i ? "、" : "") + drawn_ja[i];
    }
}

}  // namespace shadelab::course
