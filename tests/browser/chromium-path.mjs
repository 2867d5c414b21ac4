// Prints the path of the Chromium binary that @sparticuz/chromium carries (brotli-compressed in
// the package; executablePath() unpacks it into the system's temporary folder on first use and
// reuses it afterwards). Run from target/browser, where `cargo xtask test` installs the package.
import chromium from "@sparticuz/chromium";
console.log(await chromium.executablePath());
