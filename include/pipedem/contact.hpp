#pragma once
/// \file
/// \brief Module header: contact laws, cohesion, rolling resistance and the contact list.
#include "pipedem/contact/cohesion.hpp"
#include "pipedem/contact/concepts.hpp"
#include "pipedem/contact/contact_list.hpp"
#include "pipedem/contact/contact_point.hpp"
#include "pipedem/contact/cundall_strack.hpp"
#include "pipedem/contact/frictional_force.hpp"
#include "pipedem/contact/hertz_mindlin.hpp"
#include "pipedem/contact/iwashita_oda.hpp"
#include "pipedem/contact/linear_spring_dashpot.hpp"
#include "pipedem/contact/rolling_resistance.hpp"
#include "pipedem/contact/yade_rolling.hpp"
