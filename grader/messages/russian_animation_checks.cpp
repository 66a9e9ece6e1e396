// The Russian messages of stages 4 and 5, the images and the timing (checks/stage4, stage5, images, timing).
// See messages/catalog.hpp for how to translate.

#include "messages/catalog.hpp"

namespace grader {
namespace {

constexpr translation entries[] = {
    // ---- Stage 4: choose_poses (checks/stage4_interpolation.cpp) ----
    {"Stage 4. Interpolation between the poses", "Задание 4. Интерполяция между позами"},
    {"current {0}, next {1}, t {2}", "текущая {0}, следующая {1}, t {2}"},
    {"the next pose is not wrapped around: after the last pose ({0}) comes pose 0, "
     "next = (current + 1) % {1}",
     "следующая поза не переходит к началу: после последней позы ({0}) идёт поза 0, "
     "next = (current + 1) % {1}"},
    {"no wrap-around after the last pose: at time {0} the poses must be taken modulo the pose "
     "count ({1})",
     "нет перехода к началу после последней позы: в момент {0} номера поз нужно брать по модулю "
     "числа поз ({1})"},
    {"the parameter is reversed: t should grow from 0 at the current pose to 1 at the next",
     "параметр перевёрнут: t должен расти от 0 в текущей позе до 1 в следующей"},
    {"the next pose is wrong: next = (current + 1), wrapping to 0 after the last pose",
     "неверная следующая поза: next = (current + 1), а после последней позы снова 0"},
    {"always pose 0: compute the current pose from the time, e.g. floor(time)",
     "всегда поза 0: вычислите текущую позу по времени, например floor(time)"},
    {"t is the time itself, not its fraction: t = time - floor(time) lies in [0, 1)",
     "t равен самому времени, а не его дробной части: t = time - floor(time) лежит в [0, 1)"},
    {"t is taken from the wrapped pose number: t = time - floor(time), the fraction of the time "
     "itself, not time - current",
     "t взят от номера позы после перехода к началу: t = time - floor(time), дробная часть самого "
     "времени, а не time - current"},
    {"the time is rounded to the nearest pose: the current pose is floor(time), the one we come "
     "from",
     "время округлено до ближайшей позы: текущая поза — floor(time), та, из которой идёт движение"},
    {"t leaves [0, 1): it must be the fraction of the time, t = time - floor(time)",
     "t выходит из [0, 1): это должна быть дробная часть времени, t = time - floor(time)"},
    {"the pose or parameter chosen differs from floor(time) and its fraction",
     "выбранная поза или параметр не совпадает с floor(time) и его дробной частью"},
    {"the pose count is hard-coded: the poses wrap around after {0}, but there are {1}; use "
     "the argument pose_count",
     "число поз вписано в код: позы повторяются с периодом {0}, хотя их {1}; используйте "
     "аргумент pose_count"},
    {"no constant pose rate fits: compared with floor(time)",
     "не подходит ни одна постоянная скорость смены поз: сравнение с floor(time)"},
    // "поз: 6" rather than "6 poses": the English says "poses" for any count.
    {"choose_poses, first wrong at time {0} ({1} poses; {2})",
     "choose_poses, первая ошибка в момент {0} (поз: {1}; {2})"},
    {"pose rate: {0} (current = floor({1}) mod the pose count)",
     "скорость смены поз: {0} (current = floor({1}) по модулю числа поз)"},
    // Issue 19: a mistake named at the student's own rate, which is kept.
    {"t does not go with the current pose: t must be the fraction of the same scaled time that "
     "gives the pose, t = x - floor(x) where current = floor(x) mod the pose count",
     "t не согласован с текущей позой: t должен быть дробной частью того же масштабированного "
     "времени, по которому выбрана поза, t = x - floor(x), где current = floor(x) по модулю числа поз"},
    {"{0}; the pose rate ({1}) is a valid choice", "{0}; скорость смены поз ({1}) допустима"},

    // ---- Stage 4: interpolate ----
    {"lerped without normalising: use glm::slerp (a lerped quaternion is not a rotation)",
     "lerp без нормализации: используйте glm::slerp (кватернион после lerp — не поворот)"},
    {"lerped and normalised (nlerp): close, but not constant speed; use glm::slerp",
     "lerp с нормализацией (nlerp): близко, но скорость не постоянна; используйте glm::slerp"},
    {"lerped and normalised (nlerp), without the shortest path either; use glm::slerp",
     "lerp с нормализацией (nlerp), к тому же не по кратчайшему пути; используйте glm::slerp"},
    {"the shortest path is not taken: when dot(a, b) < 0, negate one quaternion before slerping "
     "(glm::slerp does)",
     "путь не кратчайший: при dot(a, b) < 0 смените знак одного из кватернионов перед slerp "
     "(glm::slerp так и делает)"},
    {"reversed: slerp(b, a, t) goes from the second to the first",
     "в обратную сторону: slerp(b, a, t) идёт от второго к первому"},
    {"not interpolated: always the first rotation", "нет интерполяции: всегда первый поворот"},
    {"not interpolated: always the second rotation", "нет интерполяции: всегда второй поворот"},
    {"reversed: mix(b, a, t) goes from the second to the first",
     "в обратную сторону: mix(b, a, t) идёт от второго к первому"},
    {"not interpolated: always the first", "нет интерполяции: всегда первое значение"},
    {"not interpolated: always the second", "нет интерполяции: всегда второе значение"},
    {"a + t * b instead of mix(a, b, t) = a + t * (b - a)",
     "a + t * b вместо mix(a, b, t) = a + t * (b - a)"},
    {"a * (1 - t) + b instead of mix(a, b, t) = a * (1 - t) + b * t",
     "a * (1 - t) + b вместо mix(a, b, t) = a * (1 - t) + b * t"},
    {"the midpoint (a + b) / 2 whatever t", "середина (a + b) / 2 при любом t"},
    {"the parameter is reversed: t = 0 must give the first transform, t = 1 the second",
     "параметр перевёрнут: t = 0 должен давать первое преобразование, t = 1 — второе"},
    {"always one pose: interpolate returns its first transform; blend the two with slerp and mix",
     "всегда одна поза: interpolate возвращает первое из двух преобразований; смешайте их через "
     "slerp и mix"},
    {"always one pose: interpolate returns its second transform; blend the two with slerp and mix",
     "всегда одна поза: interpolate возвращает второе из двух преобразований; смешайте их через "
     "slerp и mix"},
    {"rotation differs from the reference's", "поворот не совпадает с эталоном"},
    {"rotation: {0}", "поворот: {0}"},
    {"scale differs from the reference's", "масштаб не совпадает с эталоном"},
    {"scale: {0}", "масштаб: {0}"},
    {"translation differs from the reference's", "сдвиг не совпадает с эталоном"},
    {"translation: {0}", "сдвиг: {0}"},
    {"interpolate differs from the reference's", "interpolate не совпадает с эталоном"},
    {"interpolate, first wrong: from {0} to {1} at t = {2}",
     "interpolate, первая ошибка: от {0} к {1} при t = {2}"},
    {"the reference failed stage 4: {0}", "эталонное решение не справилось с заданием 4: {0}"},
    {"{0}; and {1}", "{0}; кроме того, {1}"},
    // Issue 19: a part blended at another weight than t; {0} is a formula ("1 - t", "t^2"), an
    // easing's name or "w(0.25) = 0.0625, ...", which stay as they are.
    {"blended with the weight {0} instead of t", "смешивание с весом {0} вместо t"},
    {"t is eased inside interpolate as well: the caller already eases it (stage 5), so the "
     "poses are eased twice; interpolate must blend at t as given",
     "t сглаживается ещё и внутри interpolate: вызывающий код уже сгладил его (задание 5), так что "
     "сглаживание применяется дважды; interpolate должна смешивать при том t, которое получила"},
    {"interpolate blends at {0} instead of t: the caller already eases t (stage 5); blend at t "
     "as given",
     "interpolate смешивает при {0} вместо t: вызывающий код уже сглаживает t (задание 5); "
     "смешивайте при том t, которое получено"},

    // ---- Stage 5 (checks/stage5_easing.cpp) ----
    {"Stage 5. Easing", "Задание 5. Сглаживание (easing)"},
    {"not implemented yet: no easing, ease(t) returns t",
     "ещё не реализовано: сглаживания нет, ease(t) возвращает t"},
    // {0} is the easing's name from the slides (smoothstep 3t^2 - 2t^3, ...): it stays as it is.
    {"easing: {0}", "сглаживание: {0}"},
    {"easing: a function of its own, which eases at both ends",
     "сглаживание: своя функция, замедляющая движение у обоих концов"},
    {"slope over [0, 0.01]: {0}, over [0.99, 1]: {1} (linear: 1)",
     "наклон на [0, 0.01]: {0}, на [0.99, 1]: {1} (у линейной функции: 1)"},
    {"does not ease: it slows neither out of the current pose (near t = 0) nor into the next "
     "(near t = 1); try 3t^2 - 2t^3",
     "нет сглаживания: движение не замедляется ни при выходе из текущей позы (около t = 0), ни при "
     "подходе к следующей (около t = 1); попробуйте 3t^2 - 2t^3"},
    {"does not slow into the next pose: near t = 1 it is as fast as linear or faster (an "
     "ease-in only); an easing slows at both ends, e.g. 3t^2 - 2t^3",
     "нет замедления при подходе к следующей позе: около t = 1 движение не медленнее линейного "
     "(только ease-in); сглаживание замедляет движение у обоих концов, например 3t^2 - 2t^3"},
    {"does not slow out of the current pose: near t = 0 it is as fast as linear or faster (an "
     "ease-out only); an easing slows at both ends, e.g. 3t^2 - 2t^3",
     "нет замедления при выходе из текущей позы: около t = 0 движение не медленнее линейного "
     "(только ease-out); сглаживание замедляет движение у обоих концов, например 3t^2 - 2t^3"},

    // ---- The easing's properties and the pose rate (checks/timing.cpp) ----
    {"not a number: ease must give a finite value for every t in [0, 1]",
     "не число: ease должна давать конечное значение при любом t из [0, 1]"},
    {"first at {0}", "впервые: {0}"},
    {"the ends are not kept: ease(0) must be 0 and ease(1) must be 1, so that each pose is "
     "reached",
     "концы не сохраняются: ease(0) должна быть равна 0, а ease(1) — 1, чтобы каждая поза "
     "достигалась"},
    {"leaves [0, 1]: the figure would overshoot a pose", "выходит из [0, 1]: фигура проскочит позу"},
    {"goes backwards: ease must not decrease, or the figure moves back towards the pose it "
     "left",
     "идёт назад: ease не должна убывать, иначе фигура движется обратно к позе, которую покинула"},
    {"jumps: ease must be continuous, or the figure jumps between two frames",
     "скачет: ease должна быть непрерывной, иначе фигура прыгает между двумя кадрами"},
    {"first from {0} to {1}", "впервые между {0} и {1}"},
    {"{0} pose per time unit|{0} poses per time unit",
     "{0} поза за единицу времени|{0} позы за единицу времени|{0} поз за единицу времени"},
    // A fraction: "2.5 позы".
    {"{0} poses per time unit", "{0} позы за единицу времени"},

    // ---- The images (checks/images.cpp) ----
    {"Images: the whole animation", "Картинки: вся анимация"},
    {"another valid pose rate (stage 4): the frames are drawn at the reference's poses and t",
     "другая допустимая скорость смены поз (задание 4): кадры нарисованы в позах и с t эталона"},
    {"another valid pose rate ({0}) with a mistake in choose_poses (stage 4): the frames are "
     "drawn at the poses and t it chooses at time / rate",
     "другая допустимая скорость смены поз ({0}) и ошибка в choose_poses (задание 4): кадры "
     "нарисованы в тех позах и с тем t, которые она выбирает в момент time / скорость"},
    {"another valid easing (stage 5): the frames are drawn with the reference's eased t",
     "другое допустимое сглаживание (задание 5): кадры нарисованы со сглаженным t эталона"},
    {"the reference failed stage 5: {0}", "эталонное решение не справилось с заданием 5: {0}"},
    {"the reference failed to render: {0}", "эталонное решение не смогло нарисовать кадры: {0}"},
    {"the shader does not compile or link (see stage 3)",
     "шейдер не компилируется или не компонуется (см. задание 3)"},
    {"sent images of the wrong size", "картинки пришли не того размера"},
    // "{2}% пикселей": the English says "pixels" for any count.
    {"time {0}: {1} pixels ({2}%) differ; see images/diff_{3}.png",
     "время {0}: отличаются {2}% пикселей ({1}); см. images/diff_{3}.png"},
    // "кадров: 2 из 8": the English says "frames" for any count.
    {"{0} of {1} frames differ from the reference's", "кадров, не совпадающих с эталоном: {0} из {1}"},
    // What the student's code answered for a frame that cannot be drawn right.
    {"at time {0}: {1}", "в момент {0}: {1}"},
    {"time {0}: nothing drawn: {1}", "время {0}: ничего не нарисовано: {1}"},
    {"choose_poses gave t {0}: t must lie in [0, 1]",
     "choose_poses вернула t = {0}: t должен лежать в [0, 1]"},
    {"ease({0}) gave {1}, which is not a number", "ease({0}) вернула {1}, а это не число"},
};

} // namespace

std::span<const translation> russian_animation_checks() {
    return entries;
}

} // namespace grader
