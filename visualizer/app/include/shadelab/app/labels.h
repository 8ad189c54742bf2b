// The visualizer's UI text in Japanese and English: one table, so a test can check that
// every label exists in both languages. Formula text comes from shadelab/formula.h instead.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "shadelab/derivation.h"
#include "shadelab/formula.h"
#include "shadelab/language.h"

namespace shadelab::app {

// The interface's language (language.h): ja+en, the default, shows "日本語 (English)",
// readable by both audiences.
Language next_language(Language l);  // the L key: ja+en → ja → en → ja+en
// The derivations (trace show's lines) in the interface's language; ja+en adds the English.
DerivationOptions derivation_options(Language l);

// X(id, Japanese, English)
#define SHADELAB_APP_TEXTS(X)                                                                                                      \
    X(Title, "局所照明モデル エクスプローラ", "Local-model explorer")                                                              \
    X(Angles, "角度", "Angles")                                                                                                    \
    X(Theta, "θ: 法線 N と光源方向 L", "θ: normal N to light L")                                                                   \
    X(Alpha, "α: 正反射方向 R と視線 V", "α: reflection R to view V")                                                              \
    X(Beta, "β: 視線 V と法線 N", "β: view V to normal N")                                                                         \
    X(AnglesIndependent, "3 つの角度は独立した入力（式のとおり）",                                                                 \
      "the three angles are independent inputs, as in the formulas")                                                               \
    X(Light, "光源", "Light")                                                                                                      \
    X(LightIntensity, "L_p 光源の強さ", "L_p light intensity")                                                                     \
    X(Material, "材質", "Material")                                                                                                \
    X(DiffuseK, "K_d 拡散反射係数", "K_d diffuse coefficient")                                                                     \
    X(Specular, "鏡面反射", "Specular reflection")                                                                                 \
    X(KrConstant, "K_r 定数", "K_r constant")                                                                                      \
    X(KrSchlick, "K_r(θ) シュリック近似", "K_r(θ) Schlick")                                                                        \
    X(KrValue, "K_r 鏡面反射係数", "K_r specular coefficient")                                                                     \
    X(Kr0Value, "K_r0 (θ = 0 での K_r)", "K_r0 (K_r at θ = 0)")                                                                    \
    X(InUse, "使用中", "in use")                                                                                                   \
    X(Exponent, "n 鏡面反射指数", "n specular exponent")                                                                           \
    X(LectureRange, "講義の範囲 0–10", "lecture's range 0–10")                                                                     \
    X(Ambient, "環境光", "Ambient light")                                                                                          \
    X(AmbientFraction, "割合 f·(L_d + L_r)", "fraction")                                                                           \
    X(AmbientConstant, "定数 L_c", "constant")                                                                                     \
    X(FractionValue, "f 割合（スライド: 1/10）", "f fraction (slide: 1/10)")                                                       \
    X(ConstantValue, "L_c 定数", "L_c constant")                                                                                   \
    X(AmbientNote,                                                                                                                 \
      "割合による環境光は、直接光が当たらない所で 0 になる。スライドが環境光の役目とする"   \
      "「直接光を受けない面もわずかに明るく見える」所こそ 0。定数の環境光と比べてみよう。",                                        \
      "The fraction rule gives zero ambient where there is no direct light: exactly where the "                                    \
      "slide says ambient matters (\"faces that receive no direct light still look slightly "                                      \
      "bright\"). Compare with a constant ambient.")                                                                               \
    X(Transparency, "透過", "Transparency")                                                                                        \
    X(Transparent, "透明にする", "transparent")                                                                                    \
    X(K0, "K_0 (β = 0 での K_t)", "K_0 (K_t at β = 0)")                                                                            \
    X(K1, "K_1 (β = 90° での K_t)", "K_1 (K_t at β = 90°)")                                                                        \
    X(TransparencyP, "p 透明感の強さ", "p transparency strength")                                                                  \
    X(Background, "L_b 背後の物体の明るさ", "L_b brightness behind")                                                               \
    X(TransparencyNote,                                                                                                            \
      "注意: スライドは K_t を「1 = 不透明」とするが、式のとおりなら K_t = 1 は背景だけを表す。" \
      "ShadeLab は式に従う（K_t は背景の重み、K_0 > K_1）。",                                                                      \
      "Note: the slide labels K_t \"1 = opaque\", but with the formula as written K_t = 1 "                                        \
      "shows only the background. ShadeLab follows the formula (K_t weights the background, "                                      \
      "K_0 > K_1).")                                                                                                               \
    X(Terms, "各項の計算（数値を代入）", "Every term, with the numbers substituted")                                               \
    X(ColTerm, "項", "term")                                                                                                       \
    X(ColFormula, "式", "formula")                                                                                                 \
    X(ColNumbers, "代入", "numbers")                                                                                               \
    X(ColValue, "値", "value")                                                                                                     \
    X(Result, "結果の色", "Result colour")                                                                                         \
    X(Plot, "cos^n α のグラフ", "plot of cos^n α")                                                                                 \
    X(Diagram, "ベクトル N, L, R, V", "Vectors N, L, R, V")                                                                        \
    X(DiagramFacesAway, "裏向き", "faces away")                                                                                    \
    X(PlotNoSpecular, "鏡面反射なし: 表の値 0", "no specular: the table's 0")                                                      \
    X(PlotInShadow, "影の中: 表の値 0", "in shadow: the table's 0")                                                                \
    X(MenuView, "表示", "View")                                                                                                    \
    X(MenuLanguage, "言語", "Language")                                                                                            \
    X(MenuFontScale, "文字の大きさ", "Font scale")                                                                                 \
    X(MenuHelp, "ヘルプ", "Help")                                                                                                  \
    X(MenuShortcuts, "キーボード ショートカット", "Keyboard shortcuts")                                                            \
    X(MenuQuit, "終了", "Quit")                                                                                                    \
    X(KeyLanguage, "言語を切り替え (日本語+English → 日本語 → English)",                                                           \
      "switch language (ja+en → ja → en)")                                                                                         \
    X(KeyLarger, "文字を大きく", "larger text")                                                                                    \
    X(KeySmaller, "文字を小さく", "smaller text")                                                                                  \
    X(KeyReset, "文字の大きさを戻す", "reset text size")                                                                           \
    X(KeyHelp, "ショートカットの一覧", "list the shortcuts")                                                                       \
    X(KeyQuit, "終了", "quit")                                                                                                     \
    X(KeyFullScreen, "全画面表示の切り替え", "full screen on / off")                                                               \
    X(KeyEscape, "開いているメニュー・ウィンドウ・全画面を閉じる（何も開いていなければ終了）",                                     \
      "close the open menu, window or full screen (quit when nothing is open)")                                                    \
    X(TermCosTheta, "法線と光源方向", "normal and light")                                                                          \
    X(TermCosAlpha, "正反射方向と視線", "reflection and view")                                                                     \
    X(TermCosNAlpha, "ハイライトの鋭さ", "highlight falloff")                                                                      \
    X(TermKr, "鏡面反射係数", "specular coefficient")                                                                              \
    X(TermDiffuse, "拡散反射 (ランバート)", "diffuse (Lambert)")                                                                   \
    X(TermSpecular, "鏡面反射 (フォン)", "specular (Phong)")                                                                       \
    X(TermAmbient, "環境光", "ambient")                                                                                            \
    X(TermCosBeta, "視線と法線", "view and normal")                                                                                \
    X(TermKt, "背景の重み", "background weight")                                                                                   \
    X(TermSurface, "面自身の明るさ", "the surface's own light")                                                                    \
    X(TermTransmitted, "透過光", "transmitted")                                                                                    \
    X(TermTotal, "合計 (各チャンネル)", "total (per channel)")                                                                     \
    X(TabPlayer, "プレーヤー", "Player")                                                                                           \
    X(TabExplorer, "局所照明モデル", "Local model")                                                                                \
    X(MenuFile, "ファイル", "File")                                                                                                \
    X(MenuOpen, "開く…", "Open…")                                                                                                  \
    X(PlayerTitle, "ステップ実行プレーヤー", "Step-through player")                                                                \
    X(NothingOpen,                                                                                                                 \
      "シーンかトレースを開く（ファイル → 開く、またはウィンドウへドラッグ＆ドロップ）",                                           \
      "Open a scene or a trace (File → Open, or drag and drop it onto the window)")                                                \
    X(Play, "再生", "play")                                                                                                        \
    X(Pause, "一時停止", "pause")                                                                                                  \
    X(Speed, "速さ（ステップ/秒）", "speed (steps/s)")                                                                             \
    X(GrainLabel, "単位", "grain")                                                                                                 \
    X(GrainObject, "物体", "object")                                                                                               \
    X(GrainNormal, "法線の平均", "normal averaging")                                                                               \
    X(GrainVertex, "頂点", "vertex")                                                                                               \
    X(GrainTriangle, "三角形", "triangle")                                                                                         \
    X(GrainScanline, "走査線", "scanline")                                                                                         \
    X(GrainPixel, "画素", "pixel")                                                                                                 \
    X(StepLabel, "ステップ", "step")                                                                                               \
    X(JumpTriangle, "三角形へ", "to triangle")                                                                                     \
    X(JumpScanline, "走査線 y へ", "to scanline y")                                                                                \
    X(JumpPixel, "画素 (x, y) へ", "to pixel (x, y)")                                                                              \
    X(FormulaPanel, "式（現在のステップ、数値入り）",                                                                              \
      "Formula (the current step, with its numbers)")                                                                              \
    X(AlgorithmPanel, "アルゴリズム", "Algorithm")                                                                                 \
    X(Inspector, "画素の検査", "Inspector")                                                                                        \
    X(InspectorHint, "画像の画素をクリックすると、その画素の導出と記録を表示",                                                     \
      "click a pixel of the image: its derivation and its records")                                                                \
    X(RecordsAtPixel, "この画素の記録（描画順、隠れたものも）",                                                                    \
      "the records at this pixel (drawing order, hidden ones too)")                                                                \
    X(SeekToWriter, "この画素を書いたステップへ", "seek to the step that wrote it")                                                \
    X(Written, "書き込み", "written")                                                                                              \
    X(Hidden, "隠れた（深度テストで不合格）", "hidden (failed the depth test)")                                                    \
    X(Parameters, "パラメータ", "Parameters")                                                                                      \
    X(NoScene, "トレースファイルにはシーンがないため、再トレースはできない",                                                       \
      "a trace file holds no scene: nothing to re-trace")                                                                          \
    X(ShadingLabel, "シェーディング", "shading")                                                                                   \
    X(SceneModes, "シーンの指定どおり", "as the scene says")                                                                       \
    X(ImageSize, "画像の大きさ (幅, 高さ)", "image size (width, height)")                                                          \
    X(Apply, "適用", "apply")                                                                                                      \
    X(LightPosition, "光源の位置", "light position")                                                                               \
    X(LightDirection, "光の進む方向", "light direction")                                                                           \
    X(NormalsView, "法線の平均", "Normal averaging")                                                                               \
    X(LightingView, "照明", "Lighting")                                                                                            \
    X(Compare, "比較", "Compare")                                                                                                  \
    X(CompareRow, "輝度の断面（行 y、(R + G + B)/3）",                                                                             \
      "intensity profile along row y, (R + G + B)/3")                                                                              \
    X(LightingEvaluations, "照明の計算回数", "lighting evaluations")                                                               \
    X(KeyPlay, "再生 / 一時停止", "play / pause")                                                                                  \
    X(KeyStep, "選んだ単位で 1 ステップ進む / 戻る",                                                                               \
      "one step of the chosen grain forward / back")                                                                               \
    X(KeyCoarser, "一つ粗い単位で進む / 戻る",                                                                                     \
      "one step of the next coarser grain forward / back")                                                                         \
    X(KeyHomeEnd, "最初 / 最後のステップ", "first / last step")                                                                    \
    X(KeyNewNumbers, "レッスンの問題を新しい数値で（乱数の問題）",                                                                 \
      "a lesson's random question with new numbers")                                                                               \
    X(CanvasHint,                                                                                                                  \
      "ホイール: 拡大縮小、右ドラッグ: 移動、クリック: 検査、ダブルクリック: そのステップへ",                                      \
      "wheel: zoom, right-drag: pan, click: inspect, double-click: seek to it")                                                    \
    X(Fit, "全体表示", "fit")                                                                                                      \
    X(NoLitPoint, "このステップには照明の計算がない", "no lighting is evaluated at this step")                                     \
    X(NoNormal, "このステップには法線の平均がない", "no normal averaging at this step")                                            \
    X(TracedIn, "トレース時間", "traced in")                                                                                       \
    X(OpenTitle, "ファイルを開く（シーン .json / トレース .sltrace）",                                                             \
      "Open a file (scene .json / trace .sltrace)")                                                                                \
    X(OpenLessons, "レッスン", "Lessons")                                                                                          \
    X(Cancel, "キャンセル", "cancel")                                                                                              \
    X(TruncatedTrace, "このトレースは max_bytes で打ち切られている（一部のみ）",                                                   \
      "this trace was cut at max_bytes (partial)")                                                                                 \
    X(OrbitHint, "ドラッグで回転", "drag to orbit")                                                                                \
    X(TessellationNote, "球の分割数はシーンファイルで変える（stacks, slices）",                                                    \
      "sphere tessellation: change stacks and slices in the scene file")                                                           \
    X(FirstDifference, "最初の違いへ (D)", "Go to the first difference (D)")                                                       \
    X(MarkDifferences, "色の違う画素を示す", "mark the pixels that differ")                                                        \
    X(DifferLegend, "マゼンタ = 最終画像で色が違う画素 (採点と同じ比較)",                                                          \
      "magenta = the final colour differs (compared as the grader compares)")                                                      \
    X(FollowParent, "右のトレースにこのステップはない (スパンが違う): それを含むステップを表示",                                   \
      "the right-hand trace has no such step (its span differs): showing the step that holds it")                                  \
    X(FollowMissing, "右のトレースにこのステップはない", "the right-hand trace has no such step")                                  \
    X(KeyFirstDifference, "最初の違いへ (並べて比較)", "first difference (side by side)")                                          \
    X(KeyPresent, "プレゼンテーション モード", "presentation mode")                                                                \
    X(KeyPage, "次 / 前のステップ (クリッカー)", "next / previous step (a clicker)")                                               \
    X(KeyZoomStep, "現在の三角形・走査線を拡大 / 全体表示",                                                                        \
      "zoom to the current triangle or scanline / fit")                                                                            \
    X(KeyBookmark, "このステップにしおりを付ける", "bookmark this step")                                                           \
    X(KeyBookmarkJump, "次 / 前のしおりへ", "next / previous bookmark")                                                            \
    X(NextBookmark, "次のしおり", "next bookmark")                                                                                 \
    X(PreviousBookmark, "前のしおり", "previous bookmark")                                                                         \
    X(SaveBookmarks, "しおりを保存", "save the bookmarks")                                                                         \
    X(Mark, "付ける", "mark")                                                                                                      \
    X(BookmarksNeedFile, "しおりはファイルから開いたシーンかトレースに付けられる",                                                 \
      "bookmarks are kept beside a scene or trace opened from a file")                                                             \
    X(UnsavedBookmarks, "保存していないしおりがある:", "bookmarks not saved:")                                                     \
    X(SaveAndQuit, "保存して終了", "save and quit")                                                                                \
    X(QuitWithoutSaving, "保存せずに終了", "quit without saving")                                                                  \
    X(EarlierLines, "前の行", "earlier lines")                                                                                     \
    X(FontMissing, "日本語のフォントが見つからないため英語のみ表示（fonts-ipaexfont-gothic）",                                     \
      "No font with Japanese glyphs was found (install fonts-ipaexfont-gothic); "                                                  \
      "showing English only.")

enum class Text {
#define SHADELAB_APP_TEXT_ENUM(id, ja, en) id,
    SHADELAB_APP_TEXTS(SHADELAB_APP_TEXT_ENUM)
#undef SHADELAB_APP_TEXT_ENUM
        Count
};

struct TextEntry {
    std::string_view id;  // "Theta"
    std::string_view ja;
    std::string_view en;
};
inline constexpr TextEntry kTexts[] = {
#define SHADELAB_APP_TEXT_ENTRY(id, ja, en) {#id, ja, en},
    SHADELAB_APP_TEXTS(SHADELAB_APP_TEXT_ENTRY)
#undef SHADELAB_APP_TEXT_ENTRY
};
static_assert(std::size(kTexts) == static_cast<std::size_t>(Text::Count));

// The text in the chosen language. JapaneseEnglish gives "日本語 (English)", the Japanese
// alone when both are the same, and states a shared leading symbol once:
// "K_d 拡散反射係数" + "K_d diffuse coefficient" → "K_d 拡散反射係数 (diffuse coefficient)"
// (Joined::SharedLead).
std::string label(Text t, Language l);
// label() plus "##id", so an ImGui widget keeps its identity when the language changes.
std::string widget_label(Text t, Language l);

// What a formula line's term means ("拡散反射 (ランバート)"), for the explorer's term column.
Text term_description(FormulaTerm t);

}  // namespace shadelab::app
