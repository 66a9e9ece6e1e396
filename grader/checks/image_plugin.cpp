#include "checks/image_plugin.hpp"

#include "submission/submission.hpp"

#include <dlfcn.h>
#include <future>
#include <mutex>
#include <string>

namespace grader {
namespace {

grader_compare_frame_fn load() {
    void* handle = dlopen(GRADER_IMAGE_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw grader_error(std::string("cannot load the image comparison: ") + dlerror());
    auto compare = reinterpret_cast<grader_compare_frame_fn>(dlsym(handle, "grader_compare_frame"));
    if (!compare) throw grader_error(std::string(GRADER_IMAGE_PLUGIN) + ": no grader_compare_frame");
    return compare; // never closed: OpenImageIO keeps threads and caches of its own
}

std::shared_future<grader_compare_frame_fn>& loading() {
    static std::shared_future<grader_compare_frame_fn> future;
    return future;
}

std::once_flag started;

} // namespace

void preload_image_plugin() {
    std::call_once(started, [] { loading() = std::async(std::launch::async, load).share(); });
}

grader_compare_frame_fn compare_frame_function() {
    preload_image_plugin();
    return loading().get();
}

} // namespace grader
