#pragma once
/// @file OpenNI2's driver API (Driver/OniDriverAPI.h) as this driver includes it: the header's
/// ONI_EXPORT_DRIVER uses XnLib's allocation macros, which the public headers do not define.

#ifndef XN_NEW
#define XN_NEW(type, arg) new type(arg)
#endif
#ifndef XN_DELETE
#define XN_DELETE(p) delete (p)
#endif

#include <Driver/OniDriverAPI.h>
