#pragma once
// Right: nothing.
