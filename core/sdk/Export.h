#pragma once
#include <QtGlobal>

#if defined(TELAR_SDK_BUILD)
#define TELAR_SDK_EXPORT Q_DECL_EXPORT
#else
#define TELAR_SDK_EXPORT Q_DECL_IMPORT
#endif
