// Test helper: prints the layer names of an EXR file, one per line ("(unnamed)" for plain RGBA).
#include <iostream>

#include "gratin/engine/io/ImageFile.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: exr-layers FILE.exr\n";
        return 2;
    }
    try {
        for (const std::string& name : gratin::exrLayerNames(argv[1]))
            std::cout << (name.empty() ? "(unnamed)" : name) << '\n';
        return 0;
    } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';
        return 2;
    }
}
