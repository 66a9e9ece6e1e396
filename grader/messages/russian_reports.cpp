// The Russian messages of the report writers (report/).
// See messages/catalog.hpp for how to translate.

#include "messages/catalog.hpp"

namespace grader {
namespace {

constexpr translation entries[] = {
    // core/report.cpp: the model and the hidden checks, as the reports name them
    {"{0} bone|{0} bones", "{0} кость|{0} кости|{0} костей"},
    {"{0} pose|{0} poses", "{0} поза|{0} позы|{0} поз"},
    {"{0} vertex|{0} vertices", "{0} вершина|{0} вершины|{0} вершин"},
    {"seed {0}", "зерно {0}"},
    {"{0} random pose|{0} random poses", "{0} случайная поза|{0} случайные позы|{0} случайных поз"},
    {"{0} set time|{0} set times", "{0} момент времени|{0} момента времени|{0} моментов времени"},
    {"{0} image time|{0} image times", "{0} кадр|{0} кадра|{0} кадров"},
    {"; also on {0}", "; также на {0}"},

    // check_text.cpp: the verdicts for people, and what was seen
    {"pass", "верно"},
    {"fail", "неверно"},
    {"not implemented", "не сделано"},
    {"error", "ошибка"},
    {"Seen: {0}", "Замечено: {0}"},

    // console.cpp
    {"Model: {0}", "Модель: {0}"},
    {"Public checks, against the reference's recorded answers; the instructor's grading adds hidden ones",
     "Открытые проверки, по записанным ответам эталона; при оценке преподаватель добавит скрытые"},
    {"Hidden checks ({0}):", "Скрытые проверки ({0}):"},
    {"and {0} more|and {0} more", "и ещё {0} строка|и ещё {0} строки|и ещё {0} строк"},
    {"note: {0}", "замечено: {0}"},
    {"Ignored files (not used for grading):", "Лишние файлы (при оценке не использовались):"},
    {"Total: {0}", "Итого: {0}"},

    // markdown_report.cpp (report.md, and Gradescope's output)
    {"## Skinning grader: {0}", "## Грейдер скиннинга: {0}"},
    {"**Submission:** {0}", "**Работа:** {0}"},
    {"**Model:** {0}", "**Модель:** {0}"},
    {"**Hidden checks:** {0}", "**Скрытые проверки:** {0}"},
    {"Stage", "Задание"},
    {"Points", "Баллы"},
    {"Verdict", "Вердикт"},
    {"Diagnosis", "Что не так"},
    {"**Diagnosis:** {0}", "**Что не так:** {0}"},
    {"Seen:", "Замечено:"},
    {"**Ignored files** (not used for grading):", "**Лишние файлы** (при оценке не использовались):"},
    {"**Student code ran with:**", "**Код студента выполнялся с ограничениями:**"},

    // junit_report.cpp
    {"Points: {0}", "Баллы: {0}"},

    // html_report.cpp: the student's page
    {"Grade: {0}", "Оценка: {0}"},
    {"the class", "вся группа"},
    {"Skeletal animation: {0}", "Скелетная анимация: {0}"},
    {"model {0}", "модель {0}"},
    {"graded against the reference's recorded answers (public mode)",
     "оценено по записанным ответам эталона (открытый режим)"},
    {"graded against the reference", "оценено по эталонному решению"},
    {"hidden checks: {0}", "скрытые проверки: {0}"},
    {"Check", "Проверка"},
    {"Where it is most wrong (the largest differences from the reference's):",
     "Где ошибка больше всего (наибольшие отличия от эталона):"},
    {"Where", "Где"},
    {"Largest difference", "Наибольшее отличие"},
    {"not a number", "не число"},
    {"time", "время"},
    {"reference", "эталон"},
    {"student", "студент"},
    {"difference (x4)", "разность (x4)"},
    {"{0} % of the pixels<br>differ: matches", "{0} % пикселей<br>отличаются: совпадает"},
    {"{0} % of the pixels<br>differ: fails", "{0} % пикселей<br>отличаются: не совпадает"},
    {"reference at t = {0}", "эталон при t = {0}"},
    {"student at t = {0}", "студент при t = {0}"},
    {"difference at t = {0}", "разность при t = {0}"},
    {"The animation over t = 0 to {0} ({1}; the student's drawn at the reference's moments):",
     "Анимация при t от 0 до {0} ({1}; кадры студента — в те же моменты, что у эталона):"},
    {"{0} frames|{0} frames", "{0} кадр|{0} кадра|{0} кадров"},
    {"pause", "пауза"},
    {"play", "пуск"},
    {"the reference's animation", "анимация эталона"},
    {"the student's animation", "анимация студента"},
    {"Every frame, the reference's above the student's:", "Все кадры: эталона сверху, студента снизу:"},
    {"the reference's frames", "кадры эталона"},
    {"the student's frames", "кадры студента"},
    {"The student's easing (solid) over the reference's (dashed):",
     "Сглаживание студента (сплошная линия) поверх эталонного (пунктир):"},
    {"the easing curve", "кривая сглаживания"},
    {"The student's easing over the reference's", "Сглаживание студента поверх эталонного"},
    {"Not used for grading", "Не использовались при оценке"},

    // html_report.cpp: the class's index.html and its pictures
    {"Class results", "Результаты группы"},
    {"{0}, {1} with every check passed.", "{0}; все проверки пройдены у {1}."},
    {"{0} submissions|{0} submissions", "{0} работа|{0} работы|{0} работ"},
    {"Click a column's heading to sort by it.", "Щёлкните заголовок столбца, чтобы отсортировать по нему."},
    {"the totals' histogram", "гистограмма итогов"},
    {"the share of the class that failed each check", "доля группы, не прошедшей каждую проверку"},
    {"Student", "Студент"},
    {"Status", "Статус"},
    {"(late)", "(с опозданием)"},
    {"passed", "пройдено"},
    {"failed", "не пройдено"},
    {"How many students got each tenth of the points", "Сколько студентов в каждой десятой доле баллов"},
    {"share of the points (each bar a tenth; 100% in the last)",
     "доля баллов (столбец — десятая часть; 100% в последнем)"},
    {"The share of the class that did not pass each check", "Доля группы, не прошедшей каждую проверку"},
    {"{0} of {1} ({2}%)", "{0} из {1} ({2}%)"},
    {"Each check's points, coloured by its verdict:", "Баллы за каждую проверку, цветом — её итог:"},
    {"The hidden check's points are framed with dashes, after the public check's.",
     "Баллы скрытой проверки — в пунктирной рамке, после баллов открытой."},
    {"Under each student who did not pass: the first check to fix.",
     "Под каждым студентом, не прошедшим все проверки, — что исправить сначала."},

    // class_tables.cpp: class.md ("student" is above) and Moodle's feedback comments
    {"points", "баллы"},
    {"First to fix: {0}", "Исправьте сначала: {0}"},

    // gradescope_results.cpp, prairielearn_results.cpp, classroom_results.cpp
    {"The grader could not grade this submission: {0}", "Грейдер не смог проверить эту работу: {0}"},
    {"your program at t = {0}", "ваша программа при t = {0}"},
    {"{0} of {1} points", "Баллы: {0} из {1}"},
    {"{0} picture left out: PrairieLearn takes at most 1 MiB of results|{0} pictures left out: PrairieLearn "
     "takes at most 1 MiB of results",
     "{0} картинка не вошла: PrairieLearn принимает не больше 1 МиБ результатов|{0} картинки не вошли: "
     "PrairieLearn принимает не больше 1 МиБ результатов|{0} картинок не вошло: PrairieLearn принимает не "
     "больше 1 МиБ результатов"},
    {"Grading", "Оценивание"},

    // report_changes.cpp: what changed since the last grading (grade --watch)
    {"passes", "проходит"},
    {"{0}: passes now ({1})", "{0}: теперь проходит ({1})"},
    {"{0}: no longer passes ({1}): {2}", "{0}: больше не проходит ({1}): {2}"},
    {"{0}: {1} ({2}; before: {3})", "{0}: {1} ({2}; было: {3})"},
    {"{0}: {1} points, before {2}", "{0}: баллы {1}, было {2}"},
    {"No change: {0}", "Без изменений: {0}"},
    {"Total: {0} → {1}", "Итого: {0} → {1}"},

    // html_report.cpp: the class page's similarity section
    {"Similar submissions", "Похожие работы"},
    {"Every pair of the {0} submissions compared with {1}: stages.cpp and skinning.vert apart, the "
     "skeleton's "
     "code left out of both. A pair is listed when one of them has at least {2} % of its own code in the "
     "other "
     "(passages of {3} tokens and more, at least {4} in all).",
     "Каждая пара из {0} работ сравнена программой {1}: stages.cpp и skinning.vert отдельно, код заготовки "
     "исключён из обеих. Пара показана, если у одной из работ не меньше {2} % собственного кода есть в "
     "другой (фрагменты от {3} лексем, всего не меньше {4})."},
    {"No pair shares that much.", "Таких пар нет."},
    {"{0} % of the first's own code is in the second's, {1} % of the second's in the first's",
     "{0} % собственного кода первой есть во второй, {1} % кода второй — в первой"},
    {"line {0}", "строка {0}"},
    {"lines {0}–{1}", "строки {0}–{1}"},
    {"{0} token|{0} tokens", "{0} лексема|{0} лексемы|{0} лексем"},

    // classroom_results.cpp: a check with part of its points, as two of the reporter's runners
    {"{0}: {1} of {2} points earned", "{0}: получено баллов — {1} из {2}"},
    {"{0}: {1} of {2} points lost", "{0}: потеряно баллов — {1} из {2}"},
};

} // namespace

std::span<const translation> russian_reports() {
    return entries;
}

} // namespace grader
