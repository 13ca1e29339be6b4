declare module "*.css";
declare module "lil-gui.css";
