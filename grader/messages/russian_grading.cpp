// The Russian messages of grading itself: core/, submission/, sandbox/, intake/, golden/, images/, runner/
// and main.cpp. See messages/catalog.hpp for how to translate.
//
// The stages' titles and "not implemented yet", which grading/grade.cpp says too, are the checks'
// (russian_static_checks.cpp, russian_animation_checks.cpp): a message has one translation. The
// runner (runner/) runs in the child process, which knows no report language: its fixed words are
// translated where the grader receives them (core/task_runner.cpp).

#include "messages/catalog.hpp"

namespace grader {
namespace {

constexpr translation entries[] = {
    // grading/grade.cpp, grading/hidden_checks.cpp: grading one submission
    {"stages.cpp does not compile", "stages.cpp не компилируется"},
    {"the compiler could not start: {0}", "не удалось запустить компилятор: {0}"},
    {"with other inputs (seed {0})", "на других входных данных (зерно {0})"},
    {"on {0}", "на модели {0}"},
    {"{0} (hidden)", "{0} (скрытая проверка)"},
    {"the results hold only for the public inputs (are answers written into the code?): {0}",
     "результаты верны только на открытых входных данных (ответы вписаны в код?): {0}"},

    // core/task_runner.cpp: how a child process ended
    {"crashed with a segmentation fault (SIGSEGV): a bad pointer or index, or a stack overflow",
     "программа упала с ошибкой сегментации (SIGSEGV): неверный указатель или индекс либо переполнение "
     "стека"},
    {"aborted (SIGABRT): abort(), std::terminate, a failed assert or an uncaught exception",
     "программа прервана (SIGABRT): abort(), std::terminate, сработавший assert или неперехваченное "
     "исключение"},
    {"crashed with an arithmetic error (SIGFPE), such as an integer division by zero",
     "программа упала с арифметической ошибкой (SIGFPE), например при целочисленном делении на ноль"},
    {"crashed with a bus error (SIGBUS)", "программа упала с ошибкой шины (SIGBUS)"},
    {"crashed on an illegal instruction (SIGILL)", "программа упала на недопустимой инструкции (SIGILL)"},
    {"killed: CPU time limit", "программа остановлена: исчерпан лимит процессорного времени"},
    {"killed: file size limit", "программа остановлена: превышен лимит размера файла"},
    {"killed (SIGKILL)", "программа принудительно завершена (SIGKILL)"},
    {"killed by signal {0} ({1})", "программа завершена сигналом {0} ({1})"},
    {"ran out of memory (limit {0} MiB)", "программе не хватило памяти (лимит {0} МиБ)"},
    {"{0}: cannot make a folder", "{0}: не удаётся создать папку"},
    {"a function is missing: {0}", "не хватает функции: {0}"},
    {"ended (exit code {0}) before the stage finished: exit() or _exit() called?",
     "программа завершилась (код выхода {0}) раньше, чем задание выполнено: вызван exit() или _exit()?"},
    {"exception: {0}", "исключение: {0}"},
    {"choose_poses gave pose {0}, but the poses are 0 to {1} (current {2}, next {3}): wrap around with % "
     "pose_count",
     "choose_poses вернула позу {0}, а позы нумеруются от 0 до {1} (current {2}, next {3}): переходите к "
     "началу через % pose_count"},
    {"exception of a type that is not std::exception", "исключение типа, не производного от std::exception"},
    {"could not start: {0}", "не удалось запустить: {0}"},
    {"timed out after {0} s (an endless loop?)", "превышен лимит времени {0} с (бесконечный цикл?)"},
    {"timed out after {0} s of CPU time (an endless loop?)",
     "превышен лимит процессорного времени {0} с (бесконечный цикл?)"},
    {"not finished after {0} s, twice: the machine was too busy (it waited {1} s for a processor and ran {2} "
     "s)",
     "не закончила за {0} с, дважды: машина была слишком занята (ждала процессора {1} с, работала {2} с)"},
    {"waited {0} s without finishing, twice, having run only {1} s: a sleep, or a call that blocks?",
     "ждала {0} с и не закончила, дважды, проработав лишь {1} с: sleep или блокирующий вызов?"},
    {"killed: printed more than {0} MiB", "программа остановлена: напечатала больше {0} МиБ"},
    {"sent a reply longer than the grader accepts",
     "программа прислала ответ длиннее, чем принимает грейдер"},
    {"sent a reply cut short", "программа прислала оборванный ответ"},

    // submission/: the two files and their build
    {"{0}: not found; a submission folder holds {1} and {2}",
     "{0}: не найден; в папке работы должны лежать {1} и {2}"},
    {"{0}: {1} could be the {2} to grade ({3}); a submission holds one",
     "{0}: найдено {1} {2} ({3}), и непонятно, какой проверять; в работе должен быть один"},
    {"{0} file|{0} files", "{0} файл|{0} файла|{0} файлов"},
    {"{0}: no such folder", "{0}: такой папки нет"},
    {"{0}: not a folder (a submission is a folder with {1} and {2})",
     "{0}: это не папка (работа — это папка с {1} и {2})"},
    {"the compiler was stopped after {0} s", "компилятор остановлен через {0} с"},
    {"includes {0}, which is neither the framework's nor the system's: a submission is its own two files",
     "подключает {0}, а это не файл фреймворка и не системный: работа состоит только из двух своих файлов"},
    {"{0}: not found (build the project first: cmake --build --preset default)",
     "{0}: не найден (сначала соберите проект: cmake --build --preset default)"},
    {"{0}:{1}: no '='", "{0}:{1}: нет '='"},
    {"{0}:{1}: unknown key '{2}'", "{0}:{1}: неизвестный ключ '{2}'"},
    {"{0}: incomplete recipe", "{0}: неполный рецепт сборки"},
    {"{0}: cannot take it over from the compiler's user",
     "{0}: не удаётся забрать файл у пользователя компилятора"},

    // sandbox/: confining student code
    {"its own session and process group, killed as a whole at the wall-clock limit",
     "своя сессия и группа процессов, которая завершается целиком по лимиту реального времени"},
    {"limits on CPU time, memory, processes and file size; its output captured and capped",
     "лимиты процессорного времени, памяти, числа процессов и размера файлов; вывод перехватывается, его "
     "объём ограничен"},
    {"an unprivileged user of its own (uid {0} to {1})",
     "отдельный непривилегированный пользователь (uid от {0} до {1})"},
    {"the grader's own user (the grader does not run as root)",
     "пользователь самого грейдера (грейдер запущен не от root)"},
    {"bubblewrap: no network, its own process tree, the system and the files it needs read-only, nothing "
     "else but its own working folder",
     "bubblewrap: без сети, своё дерево процессов, система и нужные файлы только для чтения, кроме своей "
     "рабочей папки больше ничего"},
    {"no bubblewrap ({0})", "без bubblewrap ({0})"},
    {"bubblewrap is not installed", "bubblewrap не установлен"},
    {"cannot make a folder to try bubblewrap in", "не удаётся создать папку для пробного запуска bubblewrap"},
    {"bubblewrap cannot start here", "bubblewrap не запускается на этой машине"},
    {"bubblewrap cannot start here: {0}", "bubblewrap не запускается на этой машине: {0}"},
    {"turned off in the config", "выключен в конфигурации"},
    {"{0}; student code runs with the limits alone", "{0}; код студентов выполняется только с лимитами"},
    {"{0}: not a folder of the grader's own user",
     "{0}: это не папка пользователя, от которого работает грейдер"},
    {"{0}: cannot make a lock file", "{0}: не удаётся создать файл блокировки"},
    {"student code runs as uid {0}, which cannot reach {1}: {2} (owner uid {3}, mode {4}) is closed to other "
     "users. Open it to them (chmod {5} {2}) or move the project, its build and the model where they may "
     "enter{6}",
     "код студентов выполняется от имени uid {0}, у которого нет доступа к {1}: {2} (владелец uid {3}, права "
     "{4}) закрыт для других пользователей. Откройте его для них (chmod {5} {2}) или перенесите проект, его "
     "сборку и модель в папку, куда они могут войти{6}"},
    {"; or let bubblewrap start as root, which needs setpriv, of util-linux, and a machine that lets root "
     "mount: it hands the children what they need itself",
     "; или дайте bubblewrap запускаться от root (для этого нужен setpriv из util-linux и машина, где root "
     "может монтировать): тогда он сам передаёт дочерним процессам всё, что им нужно"},
    {"; or turn bubblewrap on in the config: started as root, it hands the children what they need itself",
     "; или включите bubblewrap в конфигурации: запущенный от root, он сам передаёт дочерним процессам всё, "
     "что им нужно"},
    {"; or make bubblewrap work here ({0}; as root it needs setpriv, of util-linux): started as root, it "
     "hands the children what they need itself",
     "; или добейтесь, чтобы здесь работал bubblewrap ({0}; от root ему нужен setpriv из util-linux): "
     "запущенный от root, он сам передаёт дочерним процессам всё, что им нужно"},
    {"no user for a child process is free", "нет свободного пользователя для дочернего процесса"},
    {"refused to hand {0} to uid {1}: a shared folder (sticky) or not there",
     "отказано в передаче {0} пользователю uid {1}: общая папка (sticky) или её нет"},
    {"cannot hand {0} to uid {1}: {2}", "не удаётся передать {0} пользователю uid {1}: {2}"},
    {"cannot create pipes: {0}", "не удаётся создать каналы (pipe): {0}"},
    {"cannot start a process: {0}", "не удаётся запустить процесс: {0}"},
    {"warning: the grader's {0} is missing: what a child starts may outlive a killed grader; build the "
     "grader again",
     "предупреждение: нет {0} грейдера: то, что запустил дочерний процесс, может пережить убитый грейдер; "
     "соберите грейдер заново"},

    // intake/: a class's submissions, folders and archives
    {"an entry without a name", "элемент без имени"},
    {"{0}: an absolute path (an entry must lie inside the archive's folder)",
     "{0}: абсолютный путь (элемент должен лежать внутри папки архива)"},
    {"{0}: goes up out of the archive's folder (..)", "{0}: выходит за пределы папки архива (..)"},
    {"{0}: a name longer than 255 bytes", "{0}: имя длиннее 255 байт"},
    {"nested more than {0} folder deep|nested more than {0} folders deep",
     "вложен глубже чем в {0} папку|вложен глубже чем в {0} папки|вложен глубже чем в {0} папок"},
    {"unreadable", "не читается"},
    {"{0}: cannot be made a folder (a file of that name comes before it)",
     "{0}: не удаётся создать папку (раньше в архиве идёт файл с таким именем)"},
    {"holds more than {0} file|holds more than {0} files",
     "содержит больше {0} файла|содержит больше {0} файлов|содержит больше {0} файлов"},
    {"{0}: two entries of this name", "{0}: два элемента с этим именем"},
    {"{0}: cannot be written: {1}", "{0}: не удаётся записать: {1}"},
    {"{0}: damaged or encrypted ({1})", "{0}: повреждён или зашифрован ({1})"},
    {"unpacks to more than {0} MiB", "распаковывается больше чем в {0} МиБ"},
    {"{0}: a hard link", "{0}: жёсткая ссылка"},
    {"{0}: a file without a name", "{0}: файл без имени"},
    {"{0}: a symbolic link", "{0}: символическая ссылка"},
    {"{0}: not a file or a folder", "{0}: не файл и не папка"},
    {"not a .zip or .tar.gz the grader can read ({0})", "не читается как .zip или .tar.gz ({0})"},
    {"damaged ({0})", "повреждён ({0})"},
    {"{0}: cannot be made: {1}", "{0}: не удаётся создать: {1}"},
    {"--class {0}: no such folder", "--class {0}: такой папки нет"},
    {"--class {0}: not a folder or an archive", "--class {0}: это не папка и не архив"},
    {"{0} (not a file or a folder)", "{0} (не файл и не папка)"},
    {"{0} (a file of nobody's: not an archive, nor named as Moodle or Canvas name a student's file)",
     "{0} (ничей файл: не архив, и имя не такое, какое Moodle или Canvas дают файлу студента)"},
    {"--class {0}: holds no submissions (a folder or an archive per student, or a Moodle or Canvas download)",
     "--class {0}: нет ни одной работы (нужны папка или архив на каждого студента либо выгрузка из Moodle "
     "или Canvas)"},
    {"more than {0} file|more than {0} files", "больше {0} файла|больше {0} файлов|больше {0} файлов"},
    {"{0}: more than {1} MiB", "{0}: больше {1} МиБ"},
    {"{0}: cannot be copied: {1}", "{0}: не удаётся скопировать: {1}"},
    {"{0}: a symbolic link, not followed", "{0}: символическая ссылка, пропущена"},
    {"{0}: not a file or a folder, left out", "{0}: не файл и не папка, пропущено"},
    {"{0}: {1}, not unpacked", "{0}: {1} — не распаковано"},
    // intake/: names in any encoding, and a class's download that is damaged in part
    {"entry {0}: a name that cannot be read (not UTF-8, though the archive says it is)",
     "элемент {0}: имя не читается (по словам архива, оно в UTF-8, но это не UTF-8)"},
    {"entry {0}: a name that cannot be read (in UTF-8, and this machine has no UTF-8 locale, such as "
     "C.UTF-8, to read it with)",
     "элемент {0}: имя не читается (оно в UTF-8, а на этой машине нет локали UTF-8, например C.UTF-8, "
     "чтобы его прочитать)"},
    {"the rest of the download, after {0}, cannot be read: {1}",
     "остаток выгрузки после {0} не читается: {1}"},
    {"the class's download: {0}", "выгрузка группы: {0}"},

    // grading/class_grading.cpp: grading a class
    {"Submission", "Сданная работа"},
    {"{0}/{1}  {2} not passed  {3} s, about {4} s left",
     "{0}/{1}  не прошли: {2}  {3} с, осталось около {4} с"},
    {"[{0}/{1}, {2} not passed, {3} s]", "[{0}/{1}, не прошли: {2}, {3} с]"},
    {"(graded before)", "(проверена раньше)"},
    {"{0} of {1} graded before with the same grader, config and files: their reports were kept (--force "
     "grades them again)",
     "Уже проверены тем же грейдером, с той же конфигурацией и теми же файлами: {0} из {1}; их отчёты "
     "оставлены (--force проверит их заново)"},
    {"Not graded: {0}", "Не проверено: {0}"},
    {"moodle-grades.csv (Moodle's grading worksheet)", "moodle-grades.csv (ведомость оценок Moodle)"},
    {"canvas-grades.csv (Canvas's gradebook import)", "canvas-grades.csv (импорт в журнал оценок Canvas)"},
    {"Class summary: {0}, class.json, class.md{1}{2}; one folder of reports per student",
     "Сводка по группе: {0}, class.json, class.md{1}{2}; по папке отчётов на каждого студента"},
    {"Similarity: {0} of {1} submissions compared; pairs at {3} % or more: {2} ({4})",
     "Сходство: сравнено работ — {0} из {1}; пар с долей {3} % и больше: {2} ({4})"},

    // grading/watch.cpp: grade --watch
    {"--watch: cannot watch files here (inotify): {0}",
     "--watch: здесь нельзя следить за файлами (inotify): {0}"},
    {"--watch: cannot watch {0}: {1}", "--watch: нельзя следить за {0}: {1}"},
    {"--watch: cannot make a pipe: {0}", "--watch: не удалось создать канал: {0}"},
    {"Not graded ({0}): {1}", "Не проверено ({0}): {1}"},
    {"Grading again…", "Проверка заново…"},
    {"The grader could not grade ({0}): {1}", "Грейдер не смог проверить ({0}): {1}"},
    {"Since the last grading ({0}):", "С прошлой проверки ({0}):"},
    {"Watching {0}: each save grades again (Ctrl-C to stop)",
     "Слежу за {0}: каждое сохранение проверяется заново (Ctrl-C — остановить)"},
    {"Graded again ({0}):", "Проверено заново ({0}):"},
    {"Stopped watching.", "Слежение остановлено."},

    // similarity/: the similarity tester on a class
    {"--similarity needs the similarity tester's {0} on PATH (Debian's and Ubuntu's package "
     "similarity-tester: "
     "apt install similarity-tester)",
     "для --similarity нужен {0} из программы сравнения similarity-tester в PATH (пакет Debian и Ubuntu "
     "similarity-tester: apt install similarity-tester)"},
    {"the similarity tester {0} failed (exit code {1}{2}): {3}",
     "программа сравнения {0} завершилась с ошибкой (код выхода {1}{2}): {3}"},
    {"--similarity-base: no {0} (the skeleton's file, whose code every student was given)",
     "--similarity-base: нет файла {0} (файла заготовки, код которого получил каждый студент)"},

    // golden/: the reference's recorded answers (public mode)
    {"{0}: golden data not found (or not readable)", "{0}: эталонные данные не найдены (или не читаются)"},
    {"{0}: not golden data (it does not start with {1})",
     "{0}: это не эталонные данные (файл не начинается с {1})"},
    {"{0}: cut short", "{0}: файл обрезан"},
    {"{0}: golden data of format version {1}; this grader reads version {2} (make the kit again with this "
     "grader)",
     "{0}: эталонные данные формата версии {1}; этот грейдер читает версию {2} (соберите комплект заново "
     "этим грейдером)"},
    {"{0}: the checksum does not match: the file is damaged or was edited (take it again from the kit)",
     "{0}: контрольная сумма не совпадает: файл повреждён или изменён (возьмите его заново из комплекта)"},
    {"{0}: malformed: {1}", "{0}: испорчен: {1}"},
    {"{0}: its description is not JSON", "{0}: его описание — не JSON"},
    {"{0}: made for another model than {1}: public mode grades on the kit's own model only",
     "{0}: записаны для другой модели, не {1}: в открытом режиме проверка идёт только на модели комплекта"},
    {"{0}: made with {1} = {2}, but the config asks {3}: in public mode the config may change points, "
     "tolerances and limits, not the questions",
     "{0}: записаны с {1} = {2}, а конфигурация задаёт {3}: в открытом режиме конфигурация может менять "
     "баллы, допуски и лимиты, но не вопросы"},
    {"{0}: holds no answer of the reference to a question of task {1} (the grader asks what the golden data "
     "was not made for)",
     "{0}: нет ответа эталона на вопрос задачи {1} (грейдер спрашивает то, для чего эталонные данные не "
     "записывались)"},

    // images/
    {"cannot load the image comparison: {0}", "не удаётся загрузить сравнение изображений: {0}"},
    {"{0}: no grader_compare_frame", "{0}: нет функции grader_compare_frame"},

    // core/config.cpp: the instructor's config files
    {"{0}: expected a number, got {1}", "{0}: ожидалось число, получено {1}"},
    {"{0}: expected a whole number, got {1}", "{0}: ожидалось целое число, получено {1}"},
    {"must be within {0}..{1}", "должно быть в пределах {0}..{1}"},
    {"too large", "слишком большое"},
    {"must not be negative", "не может быть отрицательным"},
    {"must be at least {0}", "должно быть не меньше {0}"},
    {"{0}: {1}, got {2}", "{0}: {1}, получено {2}"},
    {"{0}: expected an object, got {1}", "{0}: ожидался объект, получено {1}"},
    {"{0}: expected true or false, got {1}", "{0}: ожидалось true или false, получено {1}"},
    {"{0}: expected a list of numbers, got {1}", "{0}: ожидался список чисел, получено {1}"},
    {"{0}: expected a list of folder names, got {1}", "{0}: ожидался список имён папок, получено {1}"},
    {"{0}: expected a folder name, got {1}", "{0}: ожидалось имя папки, получено {1}"},
    {"{0}: unknown key '{1}'", "{0}: неизвестный ключ '{1}'"},
    {"{0}: a folder, not a config file", "{0}: это папка, а не файл конфигурации"},
    {"{0}: cannot open the config: {1}", "{0}: не удаётся открыть конфигурацию: {1}"},
    {"{0}: cannot read the config: {1}", "{0}: не удаётся прочитать конфигурацию: {1}"},
    {"{0}: not valid JSON: {1}", "{0}: некорректный JSON: {1}"},
    {"{0}: hidden: enabled needs times and image_times of its own",
     "{0}: hidden: для enabled нужны собственные times и image_times"},

    // main.cpp: the command line
    {"{0} needs a value", "для {0} нужно значение"},
    {"{0} needs a value, not an empty one", "для {0} нужно непустое значение"},
    {"{0} needs a value before the option '{1}'", "для {0} нужно значение перед опцией '{1}'"},
    {"--jobs needs a whole number from 1 to 256, not '{0}'",
     "для --jobs нужно целое число от 1 до 256, а не '{0}'"},
    {"--max-grade needs a number above 0, not '{0}'", "для --max-grade нужно число больше 0, а не '{0}'"},
    {"--lang is ru or en, not '{0}'", "--lang принимает ru или en, а не '{0}'"},
    {"unknown option '{0}'", "неизвестная опция '{0}'"},
    {"--similarity-threshold needs a whole percentage from 1 to 100, not '{0}'",
     "--similarity-threshold — целое число процентов от 1 до 100, а не '{0}'"},
    {"--watch grades one submission as it is edited: not with --class, --write-golden or a platform's "
     "results",
     "--watch проверяет одну работу по ходу правки: не вместе с --class, --write-golden или результатами "
     "платформы"},
    {"--similarity compares the submissions of a class: give --class DIR",
     "--similarity сравнивает работы группы: укажите --class DIR"},
    {"more than one folder given: '{0}' and '{1}'", "указано больше одной папки: '{0}' и '{1}'"},
    {"give a FOLDER or --class DIR, not both", "укажите FOLDER или --class DIR, но не то и другое сразу"},
    {"--gradescope, --prairielearn and --classroom grade one submission, not --class",
     "--gradescope, --prairielearn и --classroom — для проверки одной работы, не для --class"},
    {"--write-golden grades the reference itself: no FOLDER, --class, --public or --golden",
     "--write-golden проверяет само эталонное решение: без FOLDER, --class, --public и --golden"},
    {"{0} (grade --help lists the options)", "{0} (список опций: grade --help)"},
    {"--out {0}: not a folder", "--out {0}: это не папка"},
    {"--out {0}: cannot make the folder: {1}", "--out {0}: не удаётся создать папку: {1}"},
    {"{0}: hidden: the hidden checks need the reference, which public mode has not",
     "{0}: hidden: скрытым проверкам нужно эталонное решение, а в открытом режиме его нет"},
    {"--write-golden: this build has no reference (a student kit?)",
     "--write-golden: в этой сборке нет эталонного решения (это комплект студента?)"},
    {"--write-golden: the reference fails its own {0}: {1}",
     "--write-golden: эталонное решение не проходит собственную проверку «{0}»: {1}"},
    {"Golden data: {0} ({1}, {2})", "Эталонные данные: {0} ({1}, {2})"},
    {"{0} answer of the reference|{0} answers of the reference",
     "{0} ответ эталона|{0} ответа эталона|{0} ответов эталона"},
    {"{0} byte|{0} bytes", "{0} байт|{0} байта|{0} байт"},
    {"Reports: {0}, report.xml (JUnit), report.md{1}; images in {2}",
     "Отчёты: {0}, report.xml (JUnit), report.md{1}; изображения в {2}"},
};

} // namespace

std::span<const translation> russian_grading() {
    return entries;
}

} // namespace grader
