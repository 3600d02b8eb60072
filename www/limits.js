// The page's size limits, in one place (the Rust side's are in src/limits.rs).

export const SMALL_DOF = 7; // up to this many DOF the whole model is developed and reduced in the background
export const HUGE_ADDENDS = 3000; // rendering asks for confirmation above this many
export const MAX_RENDER_ADDENDS = 20000; // above this many addends an expression is offered as a .tex file, not typeset
export const GRAPH_PREVIEW = 200; // graph equations shown in place of an expression too large to develop
export const MAX_FILE_BYTES = 32 * 1024 * 1024;
export const FIRST_ROWS = 8; // rows of a long aligned sum rendered at once (KaTeX output is costly to lay out); the rest in the background
export const CHUNK_ROWS = 12; // rows per background KaTeX call
export const FIRST_ENTRIES = 600; // expression entries built with the summary; the rest (a 101-DOF robot has 5353) in the background
export const ENTRY_CHUNK = 400; // entries per background step
export const FEATURED_MAX_ADDENDS = 400; // the featured expression's LaTeX comes with it up to this many addends
export const FEATURED_REDUCED_MAX = 60; // a longer expression opened in the list is not typeset a second time up here
export const TRACE_MAX_ADDENDS = 20000; // longer expressions are not traced on the page
