// The Russian messages of the bonus stage 6, dual-quaternion skinning (checks/stage6_dual_quaternions.cpp).
// See messages/catalog.hpp for how to translate.

#include "messages/catalog.hpp"

namespace grader {
namespace {

constexpr translation entries[] = {
    {"Stage 6 (bonus). Dual quaternions", "Задание 6 (бонус). Дуальные кватернионы"},
    {"the reference failed stage 6: {0}", "эталонное решение не прошло задание 6: {0}"},
    {"not handed in: the submission has no {0}", "не сдано: в работе нет {0}"},
    {"the two bones' dual quaternions are blended without choosing the shorter way: q and -q are the "
     "same rotation, so where dot(real0, real1) < 0 negate the second bone's weight (or its dual "
     "quaternion) before adding",
     "дуальные кватернионы двух костей смешиваются без выбора более короткого пути: q и -q задают один "
     "и тот же поворот, поэтому там, где dot(real0, real1) < 0, поменяйте знак веса второй кости (или её "
     "дуального кватерниона) перед сложением"},
    {"the blend is not normalised: divide both parts by the length of the blended real part",
     "смесь не нормирована: разделите обе части на длину смешанной основной (real) части"},
    {"this is linear blend skinning (stage 3's way), not dual quaternions: blend the bones' dual "
     "quaternions, then move the vertex by the blend",
     "это линейное смешивание (как в задании 3), а не дуальные кватернионы: смешайте дуальные "
     "кватернионы костей, затем преобразуйте вершину смесью"},
    {"only the real part is normalised: divide the dual part by the same length, or the translation "
     "comes out scaled",
     "нормирована только основная часть: разделите дуальную часть на ту же длину, иначе перенос "
     "получается масштабированным"},
    {"the translation is half what it should be: it is 2 * dual * conjugate(real), with the dual "
     "part 0.5 * (0, bone_translation) * bone_rotation",
     "перенос вдвое меньше нужного: он равен 2 * dual * conjugate(real), где дуальная часть — "
     "0.5 * (0, bone_translation) * bone_rotation"},
    {"the translation is twice what it should be: the dual part is 0.5 * (0, bone_translation) * "
     "bone_rotation, and the translation 2 * dual * conjugate(real)",
     "перенос вдвое больше нужного: дуальная часть равна 0.5 * (0, bone_translation) * bone_rotation, "
     "а перенос — 2 * dual * conjugate(real)"},
    {"the translation has the wrong sign: it is 2 * dual * conjugate(real), whose x, y, z are "
     "2 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz))",
     "у переноса не тот знак: он равен 2 * dual * conjugate(real), его x, y, z — "
     "2 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz))"},
    {"the dual part is made from the translation alone: it is 0.5 * (0, bone_translation) * "
     "bone_rotation, the translation multiplied by the rotation",
     "дуальная часть сделана только из переноса: она равна 0.5 * (0, bone_translation) * "
     "bone_rotation, перенос, умноженный на поворот"},
    {"the dual part's product is in the wrong order: 0.5 * (0, bone_translation) * bone_rotation, "
     "the translation first (the other order turns the translation by the bone's rotation)",
     "произведение в дуальной части не в том порядке: 0.5 * (0, bone_translation) * bone_rotation, "
     "сначала перенос (другой порядок поворачивает перенос поворотом кости)"},
    {"bone_scale is left out: scale the position by the two bones' bone_scale, weighed, before "
     "the rotation",
     "bone_scale не учтён: масштабируйте положение взвешенными bone_scale двух костей до поворота"},
    {"the scale is applied after the rotation and translation: scale the position first, then move "
     "it by the dual quaternion",
     "масштаб применён после поворота и переноса: сначала масштабируйте положение, затем "
     "преобразуйте его дуальным кватернионом"},
    {"translation applied to normals: a normal is a direction, so move it by the rotation only",
     "перенос применён к нормалям: нормаль — это направление, к ней применяется только поворот"},
    {"normals not skinned: they stay as in the rest pose; rotate them by the blend's real part",
     "нормали не скинированы: они остаются как в исходной позе; поверните их основной частью смеси"},
    {"gl_Position (what is drawn): it differs from the reference's, though the position is right: "
     "gl_Position = projection * view * vec4(position, 1.0)",
     "gl_Position (то, что рисуется): отличается от эталонного, хотя положение верно: "
     "gl_Position = projection * view * vec4(position, 1.0)"},
    {"gl_Position (what is drawn): it is never written, so nothing is drawn: end main() with "
     "gl_Position = projection * view * vec4(position, 1.0)",
     "gl_Position (то, что рисуется): ему ничего не присваивается, поэтому ничего не рисуется: "
     "закончите main() строкой gl_Position = projection * view * vec4(position, 1.0)"},
};

} // namespace

std::span<const translation> russian_bonus_checks() {
    return entries;
}

} // namespace grader
