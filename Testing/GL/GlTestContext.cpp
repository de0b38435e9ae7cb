#include "GlTestContext.h"

#include <cstdlib>
#include <cstring>
#include <memory>

#include "gratin/engine/core/Error.h"

namespace gratin::testing {
namespace {

struct State {
    std::unique_ptr<gl::HeadlessContext> context;
    std::string failure;
};

State& state() {
    // Deliberately never destroyed: GL objects held by test statics may outlive main().
    static State* s = [] {
        auto* st = new State;
        try {
            st->context = gl::HeadlessContext::create(gl::HeadlessContext::Options{.debug = true});
        } catch (const std::exception& e) {
            st->failure = e.what();
        }
        return st;
    }();
    return *s;
}

}  // namespace

gl::HeadlessContext* sharedContext() {
    return state().context.get();
}
const std::string& contextFailure() {
    return state().failure;
}

bool contextRequired() {
    const char* env = std::getenv("GRATIN_REQUIRE_GL");
    return env && std::strcmp(env, "0") != 0;
}

}  // namespace gratin::testing
