// units.js: physical unit of a metric, series column or parameter from its name.

const RULES = [
  [/^t$/, 's'],
  [/_kns$/, 'kN s'],  // prototype figures (full_*)
  [/_kn$/, 'kN'],
  [/_knpm$/, 'kN/m'],
  [/_mps$/, 'm/s'],
  [/_m3ps2$/, 'm³/s²'],
  [/^code_asce7_cd$|^scale_lambda$/, ''],
  [/^code_.*_n$/, 'N'],  // the design codes' loads
  [/^full_.*_m$/, 'm'],
  [/_star$/, ''],  // normalised forms are dimensionless
  [/_ns$/, 'N s'],
  [/_deg$|^(roll|pitch|yaw)$/, 'deg'],
  [/_g$|_g_\d+hz$|_g_raw$/, 'g'],
  [/^a[xyz]$/, 'm/s²'],
  [/stiffness/, 'N/m'],
  [/_m3$/, 'm³'],
  [/_m2$/, 'm²'],
  [/_hz$/, 'Hz'],
  [/^(fx|fy|fz)(_|$)|^(anchor_)?tension|^support(_|$)/, 'N'],
  [/^m[xyz]$/, 'N m'],
  [/^h2/, 'm'],
  [/^u2/, 'm/s'],
  [/^front_x|^[xyz]$|^dp(_body)?$|length$|breadth$|height$|diameter$|^smoothing_length$/, 'm'],
  [/_[uvw]$/, 'm/s'],
  [/^p_|pressure/, 'Pa'],
  [/(^|_)s$|_seconds$|^wall_s$|^end$|^dt/, 's'],
  [/^viscosity$/, 'm²/s'],
  [/^(max|min|at|position|elevation)$/, 'm'],
  [/^mass$|_kg$/, 'kg'],
  [/^density$/, 'kg/m³'],
];

// Unit of a name or a JSON pointer ("/mooring/stiffness" -> "N/m"); '' when dimensionless or unknown.
export function unitOf(name) {
  if (!name) return '';
  const parts = String(name).split('/').filter(Boolean);
  const last = (parts.length ? parts[parts.length - 1] : String(name)).toLowerCase();
  const key = /^\d+$/.test(last) && parts.length > 1 ? parts[parts.length - 2].toLowerCase() : last;
  if (/^(bow|stern)$/.test(parts[parts.length - 2] || '') && last === 'length') return 'fraction of L';
  if (/_over_|_to_code_/.test(key)) return '';  // a ratio (dp_over_length, fx_max_to_code_*)
  for (const [re, unit] of RULES) if (re.test(key)) return unit;
  return '';
}

// "fx_max (N)", or the bare name when it has no unit.
export function withUnit(name, label = name) {
  if (/_star$/.test(String(name))) return `${label} (normalised, –)`;
  const u = unitOf(name);
  return u ? `${label} (${u})` : label;
}
