// A measured value for RecordProperty, in scientific notation (test helper).
#ifndef PIPEDOMAIN_TEST_SCI_FORMAT_H
#define PIPEDOMAIN_TEST_SCI_FORMAT_H

#include <cstdio>
#include <string>

inline std::string sci(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3e", v);
  return buf;
}

#endif
