// The languages of the grading words: the grader's feedback (grader.h's say) and the messages
// of the student's build and of the exercise list (student_build.h, exercise_list.h).
#pragma once

#include <string>

namespace shadelab::exercises {

enum class Lang { English, Japanese, JapaneseEnglish };

// "ja" | "ja+en"; anything else is English (the grader's --lang).
Lang lang_named(const std::string& name);
const char* lang_name(Lang lang);  // "en" | "ja" | "ja+en"

// A one-line message in `lang`, as the command line words its own: ja+en gives
// "Japanese (English)" (the feedback's say() puts the English on a line of its own instead).
std::string words(Lang lang, const std::string& en, const std::string& ja);

}  // namespace shadelab::exercises
