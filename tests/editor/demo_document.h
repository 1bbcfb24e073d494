#pragma once
// resources/demo.kinema as the editor's document holds it: with the ids the document model
// gives every document it takes, so a test can compare the model's value with it.
#include "io/kinema_file.h"
#include "model/ids.h"

namespace kinema::editor::test {

inline Document demoDocument()
{
    Document doc = loadKinema(KINEMA_SOURCE_DIR "/resources/demo.kinema");
    assignMissingIds(doc);
    return doc;
}

}  // namespace kinema::editor::test
