// PLACEHOLDER so linea_widgets has a source until the canvas lands; delete when it does.
namespace linea { void widgetsPlaceholder() {} }
