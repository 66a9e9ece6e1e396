// The Russian messages of stages 1 to 3 (checks/stage1..3, checks/compare, checks/context).
// See messages/catalog.hpp for how to translate.
//
// "{0}; and {1}", "scale: {0}" and "translation: {0}", which stages 2, 3 and checks/compare say too,
// are in russian_animation_checks.cpp: a message has one translation.

#include "messages/catalog.hpp"

namespace grader {
namespace {

constexpr translation entries[] = {
    // The checks' titles and what every stage says.
    {"Stage 1. Static pose", "Задание 1. Статическая поза"},
    {"Stage 2. Bone uniforms", "Задание 2. Uniform-переменные костей"},
    {"Stage 3. Skinning in the shader", "Задание 3. Скиннинг в шейдере"},
    {"not implemented yet", "ещё не реализовано"},
    {"sent a malformed reply: {0}", "ответ в неверном формате: {0}"},

    // checks/context: the poses' names, what the student's code printed.
    {"random pose {0}", "случайная поза {0}"},
    {"it printed: {0}", "ваш код напечатал: {0}"},
    // checks/context: a check the grader, not the student's code, could not run.
    {"the grader could not run this check: {0}", "грейдер не смог выполнить эту проверку: {0}"},

    // checks/compare: expected and got, the parts of a transform.
    {"expected {0}, got {1}", "ожидалось {0}, получено {1}"},
    {"rotation wxyz {0}, scale {1}, translation {2}", "поворот wxyz {0}, масштаб {1}, сдвиг {2}"},
    {"rotation wxyz: {0}", "поворот wxyz: {0}"},

    // Stage 1: the ways of composing a pose wrong.
    {"the parent's transform is taken from the pose (pose[parent]), not its computed one (result[parent]): "
     "the chain stops one level up",
     "преобразование родителя берётся из позы (pose[parent]), а не уже посчитанное (result[parent]): "
     "цепочка обрывается на уровень выше"},
    {"the previous bone (result[i - 1]) is used, not the parent (bones[i].parent_id)",
     "берётся предыдущая кость (result[i - 1]), а не родитель (bones[i].parent_id)"},
    {"the root is not copied from the pose: it stays the identity; a bone with parent_id == -1 takes pose[i]",
     "корень не копируется из позы: он остаётся тождественным преобразованием; кость с parent_id == -1 "
     "берёт pose[i]"},
    {"the rotations are multiplied in the wrong order: parent * local, not local * parent",
     "повороты перемножаются в неверном порядке: нужно parent * local, а не local * parent"},
    {"the parent's rotation is not applied", "поворот родителя не применяется"},
    {"the parent's scale is not applied", "масштаб родителя не применяется"},
    {"the scale is ignored when composing: bone_pose's operator* multiplies the scales too",
     "масштаб не учитывается при композиции: operator* у bone_pose перемножает и масштабы"},
    {"the parent's scale is not applied to the translation: a * b moves by a.scale * rotate(a.rotation, "
     "b.translation) + a.translation",
     "масштаб родителя не применяется к сдвигу: a * b сдвигает на a.scale * rotate(a.rotation, "
     "b.translation) + a.translation"},
    {"the translation is not rotated by the parent", "поворот родителя не применяется к сдвигу"},
    {"the translation is neither rotated nor scaled by the parent",
     "к сдвигу не применяются ни поворот, ни масштаб родителя"},
    {"the parent's translation is not added", "сдвиг родителя не прибавляется"},
    {"the parent's translation is not applied (only the bone's own)",
     "сдвиг родителя не применяется (только собственный сдвиг кости)"},
    {"the translations are composed the wrong way round: the child's transform is applied to the parent's "
     "translation",
     "сдвиги складываются в обратном порядке: преобразование дочерней кости применяется к сдвигу родителя"},
    {"the parent is multiplied on the wrong side: use result[parent] * pose[i], not pose[i] * result[parent]",
     "родитель умножается не с той стороны: нужно result[parent] * pose[i], а не pose[i] * result[parent]"},
    {"no hierarchy: each bone keeps its own transform from the pose; multiply it on the left by the parent's "
     "computed transform",
     "нет иерархии: каждая кость оставляет своё преобразование из позы; умножьте его слева на уже "
     "посчитанное преобразование родителя"},
    {"always uses poses[{0}]: compose the pose passed in as `pose` instead",
     "всегда берёт poses[{0}]: вычисляйте вместо неё позу, переданную в параметре `pose`"},
    {"gives the same transforms whatever pose it is given: compose the pose passed in as `pose`",
     "возвращает одни и те же преобразования для любой позы: вычисляйте позу, переданную в параметре `pose`"},

    // Stage 1: the diagnosis and its details.
    {"wrong number of poses in the reply", "неверное число поз в ответе"},
    {"the reference failed stage 1: {0}", "эталонное решение не прошло задание 1: {0}"},
    {"the grader's mistake models failed: {0}", "модели ошибок проверяющей программы не дали ответа: {0}"},
    {"returns {0} {1}: one per bone is expected (is a bone count written into the code? use bones.size())",
     "возвращает {0} {1}: нужно по одному на кость (не вписано ли число костей в код? используйте "
     "bones.size())"},
    {"{0} transforms|{0} transforms", "{0} преобразование|{0} преобразования|{0} преобразований"},
    {"for {0} bones|for {0} bones", "для {0} кости|для {0} костей|для {0} костей"},
    {"first seen with {0}", "впервые замечено: {0}"},
    {"first wrong: {0}, bone {1} (parent {2})", "первая ошибка: {0}, кость {1} (родитель {2})"},
    {"tolerance: {0} on each entry of the bone's 4x4 matrix",
     "допуск: {0} на каждый элемент матрицы 4x4 кости"},
    {"bone {0} holds a number that is not finite (NaN or infinity): look for a division by zero, or a sqrt "
     "or acos of a value out of range",
     "в преобразовании кости {0} есть NaN или бесконечность: поищите деление на ноль или sqrt либо acos от "
     "значения вне допустимого диапазона"},
    {"the composed transforms differ from the reference's",
     "посчитанные преобразования отличаются от эталонных"},
    {"bone {0} (parent {1}), worst in {2}", "кость {0} (родитель {1}), хуже всего: {2}"},

    // Stage 2: the locations.
    {"arrays swapped: the location of {0}[{1}] is stored as {2}",
     "массивы перепутаны: location для {0}[{1}] записан в {2}"},
    {"the locations are off by one: element i of the array must hold the location of \"{0}[i]\", not of [i + "
     "1]",
     "location сдвинуты на один: элемент i массива должен хранить location для \"{0}[i]\", а не для [i + 1]"},
    {"no location for any {0}[i]: the name must be exactly \"{0}[0]\", \"{0}[1]\", ...",
     "не найден location ни для одного {0}[i]: имя должно быть ровно \"{0}[0]\", \"{0}[1]\", ..."},
    {"{0} not looked up: look up all {1} elements of each array",
     "не найдены location для {0}: найдите location всех {1} элементов каждого массива"},
    {"{0} not looked up ({1} are): look up all {2} elements of each array",
     "не найдены location для {0} (для {1} найдены): найдите location всех {2} элементов каждого массива"},
    {"{0} and {1}", "{0} и {1}"},
    // What the names looked up tell ({0}: the names in quotes).
    {"looked up {0} without an index, which is the location of element 0 alone: element i is named "
     "\"{1}[\" + std::to_string(i) + \"]\"",
     "location запрошен по имени {0} без индекса, а это location одного лишь элемента 0: элемент i "
     "называется \"{1}[\" + std::to_string(i) + \"]\""},
    {"looked up {0} for every element: element i is named \"{1}[\" + std::to_string(i) + \"]\"",
     "для каждого элемента запрошен location по имени {0}: элемент i называется \"{1}[\" + "
     "std::to_string(i) + \"]\""},
    {"looked up {0}: the brackets around the index are missing, as in \"{1}[0]\"",
     "location запрошен по имени {0}: у индекса нет квадратных скобок, нужно как в \"{1}[0]\""},
    {"looked up {0}: the index goes into the name as a number, \"{1}[\" + std::to_string(i) + \"]\"",
     "location запрошен по имени {0}: в имя подставляется сам номер, \"{1}[\" + std::to_string(i) + \"]\""},
    {"no location for any {0}[i]: looked up \"{1}\", which the shader does not have; the name must be "
     "exactly "
     "\"{0}[0]\", \"{0}[1]\", ...",
     "не найден location ни для одного {0}[i]: запрошено имя \"{1}\", которого в шейдере нет; имя должно "
     "быть ровно \"{0}[0]\", \"{0}[1]\", ..."},
    {"wrong location for {0}[{1}]", "неверный location для {0}[{1}]"},
    {"your skinning.vert declares {0} with {1}: the slides ask for {2} elements each, as many as a model may "
     "have bones",
     "ваш skinning.vert объявляет {0} размером {1}: по заданию в каждом массиве {2} элемента, столько "
     "костей может быть у модели"},
    {"{0} element|{0} elements", "{0} элемент|{0} элемента|{0} элементов"},

    // Stage 2: the values.
    {"OpenGL refused {0} on {1}[{2}] ({3}), so nothing was set: {1} is a {4}, set it with {5}",
     "OpenGL отверг вызов {0} для {1}[{2}] ({3}), и ничего не записано: {1} имеет тип {4}, задавайте его "
     "через {5}"},
    {"{0} was set in one call from the bone_poses array itself: a bone_pose holds 8 floats (rotation, scale, "
     "translation), so element i gets pieces of other bones; gather the values into an array of {1} first, "
     "or set each element with {2}",
     "{0} задан одним вызовом прямо из массива bone_poses, но в bone_pose 8 чисел (поворот, масштаб, сдвиг), "
     "и элементу i достаются части других костей: сначала соберите значения в отдельный массив {1} или "
     "задавайте каждый элемент через {2}"},
    {"nothing uploaded: call glUniform4f/3f/1f with the locations found",
     "ничего не загружено: вызывайте glUniform4f/3f/1f с найденными location"},
    {"bone {0} not uploaded: upload every bone of bone_poses, from 0 to bone_poses.size() - 1",
     "не загружены кости {0}: загрузите все кости из bone_poses, от 0 до bone_poses.size() - 1"},
    {"bone {0} not uploaded (bone {1} is): upload every bone of bone_poses, from 0 to bone_poses.size() - 1",
     "не загружены кости {0} (загружены {1}): загрузите все кости из bone_poses, от 0 до bone_poses.size() "
     "- 1"},
    {"{0} is never uploaded (scale missing)", "{0} ни разу не загружается (нет масштаба)"},
    {"{0} is never uploaded", "{0} ни разу не загружается"},
    {"{0}[{1}] not uploaded", "не загружены {0}[{1}]"},
    {"every element gets the transform of bone 0: element i must get bone_poses[i]",
     "каждый элемент получает преобразование кости 0: элемент i должен получать bone_poses[i]"},
    {"the bone index is off by one: element i gets bone_poses[i {0} 1], it must get bone_poses[i]",
     "номер кости сдвинут на один: элемент i получает bone_poses[i {0} 1], а должен получать bone_poses[i]"},
    {"quaternion sent as (x, y, z, w): the shader expects (w, x, y, z), so pass q.w, q.x, q.y, q.z",
     "кватернион передан как (x, y, z, w): шейдер ждёт (w, x, y, z), так что передавайте q.w, q.x, q.y, q.z"},
    {"the rotation is sent inverted (w, -x, -y, -z): pass q.w, q.x, q.y, q.z as they are",
     "поворот передан обратным (w, -x, -y, -z): передавайте q.w, q.x, q.y, q.z как есть"},
    {"the rotation read back differs from the one uploaded",
     "прочитанный поворот отличается от загруженного"},
    {"the translation is wrong: bone_translation[i] gets the translation of bone i",
     "неверный сдвиг: в bone_translation[i] должен попасть сдвиг кости i"},
    {"the scale is wrong: bone_scale[i] gets the scale of bone i",
     "неверный масштаб: в bone_scale[i] должен попасть масштаб кости i"},
    {"first wrong location: {0}[{1}]: expected {2}, got {3}",
     "первый неверный location: {0}[{1}]: ожидался {2}, получен {3}"},
    {"first wrong value: bone {0} of {1} sent", "первое неверное значение: кость {0} из {1} переданных"},

    // Stage 3: what one bone does to a point or a normal.
    {"the scale is ignored", "масштаб не учитывается"},
    {"the translation is missing", "нет сдвига"},
    {"the rotation is missing", "нет поворота"},
    {"scaled after translating: scale * (rotate(q, p) + translation)",
     "масштаб применён после сдвига: scale * (rotate(q, p) + translation)"},
    {"translated before rotating: scale * rotate(q, p + translation)",
     "сдвиг применён до поворота: scale * rotate(q, p + translation)"},
    {"rotated the other way (the conjugate quaternion): bone_rotation is (w, x, y, z) and rotate(q, v) "
     "already turns v by q",
     "поворот в обратную сторону (сопряжённый кватернион): bone_rotation — это (w, x, y, z), и rotate(q, v) "
     "уже поворачивает v на q"},
    {"the quaternion is read as (x, y, z, w): bone_rotation holds (w, x, y, z), so its .x is w and .yzw the "
     "axis part, as rotate() takes it",
     "кватернион прочитан как (x, y, z, w): в bone_rotation лежит (w, x, y, z), так что его .x — это w, а "
     ".yzw — векторная часть, как и принимает rotate()"},
    {"normals rotated without the bone's scale (or each bone's normal normalised before the two are "
     "weighed): where two bones of different scale meet, the blend tilts; use bone_scale * "
     "rotate(bone_rotation, normal) as for positions, without the translation, and normalise only the sum",
     "нормали повёрнуты без масштаба кости (или нормаль каждой кости нормализована до смешивания с весами): "
     "там, где встречаются две кости с разным масштабом, смешанная нормаль наклоняется; используйте "
     "bone_scale * rotate(bone_rotation, normal), как для положений, но без сдвига, и нормализуйте только "
     "сумму"},
    {"translation applied to normals: a normal is a direction, so use only scale and rotation for it",
     "к нормалям применён сдвиг: нормаль — это направление, для неё нужны только масштаб и поворот"},
    {"normals not skinned: they stay as in the rest pose; rotate them with the bones too",
     "нормали не проходят скиннинг: они остаются как в исходной позе; поворачивайте их вместе с костями"},
    {"normals rotated the other way (the conjugate quaternion)",
     "нормали повёрнуты в обратную сторону (сопряжённый кватернион)"},
    {"normals rotated by the quaternion read as (x, y, z, w)",
     "нормали повёрнуты кватернионом, прочитанным как (x, y, z, w)"},
    {"the scale is ignored: a bone maps p to bone_scale * rotate(bone_rotation, p) + bone_translation",
     "масштаб не учитывается: кость переводит p в bone_scale * rotate(bone_rotation, p) + bone_translation"},
    {"not skinned: in_position is used as it is, without the bones' transforms",
     "без скиннинга: in_position взят как есть, без преобразований костей"},
    {"normals transformed by each bone's inverse transpose, which divides by the bone's scale: where two "
     "bones of different scale meet, the blend tilts; the slides transform normals as positions, without "
     "the translation: bone_scale * rotate(bone_rotation, normal)",
     "нормали преобразованы обратной транспонированной матрицей каждой кости, а она делит на масштаб кости: "
     "там, где встречаются две кости с разным масштабом, смешанная нормаль наклоняется; по слайдам нормали "
     "преобразуются как положения, но без сдвига: bone_scale * rotate(bone_rotation, normal)"},
    {"normals transformed by the inverse of each bone's matrix: it turns them the other way; the slides "
     "transform normals as positions, without the translation",
     "нормали преобразованы обратной матрицей каждой кости: она поворачивает их в обратную сторону; по "
     "слайдам нормали преобразуются как положения, но без сдвига"},
    {"normals transformed by the inverse transpose of the weighed sum of the bones' matrices: the slides "
     "weigh the bones' normals as positions, without the translation: in_bone_weight.x * bone_scale * "
     "rotate(bone_rotation, normal) + ...",
     "нормали преобразованы обратной транспонированной матрицей от взвешенной суммы матриц костей: по "
     "слайдам нормали костей смешиваются с весами, как положения, но без сдвига: in_bone_weight.x * "
     "bone_scale * rotate(bone_rotation, normal) + ..."},
    {"normals transformed by the inverse of the weighed sum of the bones' matrices: the slides weigh the "
     "bones' normals as positions, without the translation",
     "нормали преобразованы обратной матрицей от взвешенной суммы матриц костей: по слайдам нормали костей "
     "смешиваются с весами, как положения, но без сдвига"},

    // Stage 3: how the two bones are weighed, where `model` comes in.
    {"one bone only: the second bone in in_bone_id.y and the weights in in_bone_weight are not used",
     "только одна кость: вторая кость из in_bone_id.y и веса из in_bone_weight не используются"},
    {"the weights are ignored: weigh each bone's result with in_bone_weight",
     "веса не учитываются: умножайте результат каждой кости на её вес из in_bone_weight"},
    {"the weights are swapped: in_bone_weight.x goes with in_bone_id.x",
     "веса перепутаны: in_bone_weight.x относится к in_bone_id.x"},
    {"the second bone is left out: add in_bone_weight.y times the second bone's result",
     "вторая кость пропущена: прибавьте результат второй кости, умноженный на in_bone_weight.y"},
    {"the weights are divided by 255 again: in_bone_weight is already normalised to [0, 1]",
     "веса ещё раз поделены на 255: in_bone_weight уже приведён к [0, 1]"},
    {"the first weight is used for both bones: in_bone_weight.y goes with in_bone_id.y",
     "первый вес взят для обеих костей: in_bone_weight.y относится к in_bone_id.y"},
    {"the second weight is used for both bones: in_bone_weight.x goes with in_bone_id.x",
     "второй вес взят для обеих костей: in_bone_weight.x относится к in_bone_id.x"},
    {"the translations are added without their weights: weigh each bone's whole result, in_bone_weight.x * "
     "(bone_scale * rotate(bone_rotation, p) + bone_translation) + ...",
     "сдвиги прибавлены без весов: умножайте на вес весь результат кости, in_bone_weight.x * (bone_scale * "
     "rotate(bone_rotation, p) + bone_translation) + ..."},
    {"only the first bone's translation is added, and without its weight: weigh each bone's whole result, "
     "in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + bone_translation) + ...",
     "прибавлен только сдвиг первой кости, и без веса: умножайте на вес весь результат кости, "
     "in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + bone_translation) + ..."},
    {"the first bone's translation is added without its weight: weigh each bone's whole result, translation "
     "included",
     "сдвиг первой кости прибавлен без веса: умножайте на вес весь результат кости, вместе со сдвигом"},
    {"the second bone's translation is added without its weight: weigh each bone's whole result, "
     "translation included",
     "сдвиг второй кости прибавлен без веса: умножайте на вес весь результат кости, вместе со сдвигом"},
    {"only the translations are weighed: the scaled and rotated points are added without their weights; "
     "weigh each bone's whole result, in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + "
     "bone_translation) + ...",
     "на веса умножены только сдвиги: масштабированные и повёрнутые точки прибавлены без весов; умножайте "
     "на вес весь результат кости, in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + "
     "bone_translation) + ..."},
    {"the first bone's scaled and rotated point is added without its weight: weigh each bone's whole result, "
     "in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + bone_translation)",
     "масштабированная и повёрнутая точка первой кости прибавлена без веса: умножайте на вес весь результат "
     "кости, in_bone_weight.x * (bone_scale * rotate(bone_rotation, p) + bone_translation)"},
    {"the second bone's scaled and rotated point is added without its weight: weigh each bone's whole "
     "result, in_bone_weight.y * (bone_scale * rotate(bone_rotation, p) + bone_translation)",
     "масштабированная и повёрнутая точка второй кости прибавлена без веса: умножайте на вес весь результат "
     "кости, in_bone_weight.y * (bone_scale * rotate(bone_rotation, p) + bone_translation)"},
    {"the model matrix is missing: apply `model` after the skeletal transforms",
     "нет матрицы модели: примените `model` после преобразований костей"},
    {"the model matrix is applied in the wrong place: first the bones, then `model`",
     "матрица модели применена не там: сначала кости, потом `model`"},
    {"the model matrix is missing: apply mat3(model) after the skeletal transforms",
     "нет матрицы модели: примените mat3(model) после преобразований костей"},
    {"the model matrix is applied in the wrong place: first the bones, then mat3(model)",
     "матрица модели применена не там: сначала кости, потом mat3(model)"},
    {"the model matrix is applied twice: apply `model` once, after the skeletal transforms",
     "матрица модели применена дважды: примените `model` один раз, после преобразований костей"},
    {"the model matrix's translation is missing: a point is multiplied as vec4(p, 1.0), not vec4(p, 0.0)",
     "нет сдвига матрицы модели: точку умножают как vec4(p, 1.0), а не vec4(p, 0.0)"},
    {"the model matrix is applied twice: apply mat3(model) once, after the skeletal transforms",
     "матрица модели применена дважды: примените mat3(model) один раз, после преобразований костей"},
    {"the model matrix's translation is applied to normals: a normal is a direction; use mat3(model), or "
     "model * vec4(normal, 0.0)",
     "к нормалям применён сдвиг матрицы модели: нормаль — это направление; используйте mat3(model) или "
     "model * vec4(normal, 0.0)"},
    {"normals turned by the inverse of model's rotation (inverse(model) or transpose(model) alone): use "
     "mat3(model), or its inverse transpose, transpose(inverse(mat3(model)))",
     "нормали повёрнуты обратным поворотом матрицы модели (одно только inverse(model) или transpose(model)): "
     "используйте mat3(model) или обратную к ней транспонированную, transpose(inverse(mat3(model)))"},

    // Stage 3: how gl_Position takes the world position to the screen.
    {"the view matrix is missing: gl_Position = projection * view * (the world position)",
     "нет матрицы вида: gl_Position = projection * view * (положение в мировых координатах)"},
    {"the projection matrix is missing: gl_Position = projection * view * (the world position)",
     "нет матрицы проекции: gl_Position = projection * view * (положение в мировых координатах)"},
    {"view and projection are missing: gl_Position = projection * view * (the world position)",
     "нет матриц вида и проекции: gl_Position = projection * view * (положение в мировых координатах)"},
    {"view and projection are multiplied in the wrong order: gl_Position = projection * view * (the world "
     "position)",
     "матрицы вида и проекции перемножены не в том порядке: gl_Position = projection * view * (положение в "
     "мировых координатах)"},
    {"gl_Position is made of a vec4 with w = 0: a point is vec4(position, 1.0)",
     "gl_Position получен из vec4 с w = 0: точка — это vec4(position, 1.0)"},
    {"it is never written, so nothing is drawn: end main() with gl_Position = projection * view * "
     "vec4(position, 1.0)",
     "он нигде не записывается, и ничего не рисуется: закончите main() строкой gl_Position = projection * "
     "view * vec4(position, 1.0)"},

    // Stage 3: the diagnosis and its details.
    {"wrong counts in the reply", "в ответе неверное число поз или вершин"},
    {"the reference failed stage 3: {0}", "эталонное решение не прошло задание 3: {0}"},
    {"the shader does not compile or link", "шейдер не компилируется или не компонуется"},
    {"not implemented yet: the vertices stay in the rest pose",
     "ещё не реализовано: вершины остаются в исходной позе"},
    {"they differ from the reference's", "они отличаются от эталонных"},
    {"positions: {0}", "положения: {0}"},
    {"normals: {0}", "нормали: {0}"},
    {"it differs from the reference's", "он отличается от эталонного"},
    {"it differs from the reference's, though gl_Position is right: compute both from the same skinned point",
     "он отличается от эталонного, хотя gl_Position верен: вычисляйте оба из одной и той же точки после "
     "скиннинга"},
    {"gl_Position (what is drawn): {0}", "gl_Position (то, что рисуется): {0}"},
    {"the position output (world space, for the lighting): {0}",
     "выход position (мировые координаты, для освещения): {0}"},
    {"the positions are right", "положения верны"},
    {"the normals are right", "нормали верны"},
    {"gl_Position is right", "gl_Position верен"},
    {"gl_Position and the normals are right", "gl_Position и нормали верны"},
    {"the position output is right", "выход position верен"},
    {"the position output and the normals are right", "выход position и нормали верны"},
    {"{0}; {1}", "{0}; {1}"},
    {"first wrong position: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
     "первое неверное положение: вершина {0} (кости {1}, {2}, веса {3}/255, {4}/255), {5}"},
    {"first wrong normal: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
     "первая неверная нормаль: вершина {0} (кости {1}, {2}, веса {3}/255, {4}/255), {5}"},
    {"first wrong gl_Position: vertex {0} (bones {1}, {2}, weights {3}/255, {4}/255) in {5}",
     "первый неверный gl_Position: вершина {0} (кости {1}, {2}, веса {3}/255, {4}/255), {5}"},
    {"gl_Position: {0}", "gl_Position: {0}"},
    {"position: {0}", "положение: {0}"},
    {"normal: {0}", "нормаль: {0}"},
    {"tolerance: {0} for positions and gl_Position, {1} for unit normals",
     "допуск: {0} для положений и gl_Position, {1} для единичных нормалей"},
    {"position of vertex {0} (bones {1}, {2}), worst in {3}",
     "положение вершины {0} (кости {1}, {2}), хуже всего: {3}"},
    {"normal of vertex {0} (bones {1}, {2}), worst in {3}",
     "нормаль вершины {0} (кости {1}, {2}), хуже всего: {3}"},
    {"gl_Position of vertex {0} (bones {1}, {2}), worst in {3}",
     "gl_Position вершины {0} (кости {1}, {2}), хуже всего: {3}"},
};

} // namespace

std::span<const translation> russian_static_checks() {
    return entries;
}

} // namespace grader
