/**
 * @file    vtkPostFXSettingRule.h
 * @brief   The one rule of the PostFX numeric settings, for the passes and the ParaView view.
 *
 * A value is clamped to the setting's documented range (+/-Inf go to the
 * ends); NaN is not a value: the setting keeps its current one. Callers
 * report NaN (the passes warn once, vtkPostFXSetClampMacro; the ParaView view
 * warns on each NaN and each clamp). Not wrapped.
 */
#ifndef vtkPostFXSettingRule_h
#define vtkPostFXSettingRule_h

#include <cmath> // For std::isnan

namespace vtkPostFXSettingRule
{
/** The value a setter stores: `value` clamped to [min, max], or `current` for NaN. */
template <class T>
T Apply(T value, T min, T max, T current)
{
  if (std::isnan(static_cast<double>(value)))
  {
    return current;
  }
  return value < min ? min : (value > max ? max : value);
}

/** Whether the rule ignores `value` (NaN). */
template <class T>
bool Ignores(T value)
{
  return std::isnan(static_cast<double>(value));
}
}

#endif
// VTK-HeaderTest-Exclude: vtkPostFXSettingRule.h
