// xdnd_drop.cpp: a test helper program, not a test: drops one file on a window the
// way a file manager does, by the X11 drag-and-drop protocol (XDND, version 5), which
// xdotool cannot do. Usage: furlab_xdnd_drop WINDOW_NAME FILE. It finds the top-level
// window named WINDOW_NAME that takes drops (has XdndAware), sends XdndEnter offering
// text/uri-list, XdndPosition over the window's centre, waits for an XdndStatus that
// accepts, sends XdndDrop, hands over "file:///FILE\r\n" (percent-encoded) when the
// window asks for the XdndSelection, and exits 0 once the window sends XdndFinished.
// Exits 1 with a line on stderr saying which step failed; every wait is bounded
// (60 s) only so that a broken drop ends instead of hanging the test. Xlib only.
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <poll.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

namespace {

Display* dpy = nullptr;

Atom atom(const char* name) { return XInternAtom(dpy, name, False); }

bool has_name(Window w, const std::string& name) {
    XTextProperty prop;
    if (!XGetWMName(dpy, w, &prop) || !prop.value) return false;
    const bool same = std::string(reinterpret_cast<const char*>(prop.value), prop.nitems) == name;
    XFree(prop.value);
    return same;
}

bool xdnd_aware(Window w) {
    Atom type;
    int format;
    unsigned long count, after;
    unsigned char* data = nullptr;
    const bool ok = XGetWindowProperty(dpy, w, atom("XdndAware"), 0, 1, False, XA_ATOM, &type, &format, &count,
                                       &after, &data) == Success &&
                    type == XA_ATOM && count == 1;
    if (data) XFree(data);
    return ok;
}

// Depth first under `w`: the window named `name` that takes XDND drops.
Window find_target(Window w, const std::string& name) {
    if (has_name(w, name) && xdnd_aware(w)) return w;
    Window root, parent, *children = nullptr;
    unsigned n = 0;
    if (!XQueryTree(dpy, w, &root, &parent, &children, &n)) return 0;
    Window found = 0;
    for (unsigned i = 0; i < n && !found; ++i) found = find_target(children[i], name);
    if (children) XFree(children);
    return found;
}

void send(Window target, Window source, const char* type, long l1, long l2, long l3, long l4) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.display = dpy;
    e.xclient.window = target;
    e.xclient.message_type = atom(type);
    e.xclient.format = 32;
    e.xclient.data.l[0] = static_cast<long>(source);
    e.xclient.data.l[1] = l1;
    e.xclient.data.l[2] = l2;
    e.xclient.data.l[3] = l3;
    e.xclient.data.l[4] = l4;
    XSendEvent(dpy, target, False, NoEventMask, &e);
    XFlush(dpy);
}

// Answers a request for the XdndSelection with the uri list (anything else: refused).
void answer(const XSelectionRequestEvent& req, const std::string& uri_list) {
    XEvent reply{};
    reply.xselection.type = SelectionNotify;
    reply.xselection.display = dpy;
    reply.xselection.requestor = req.requestor;
    reply.xselection.selection = req.selection;
    reply.xselection.target = req.target;
    reply.xselection.time = req.time;
    reply.xselection.property = None;
    if (req.selection == atom("XdndSelection") && req.target == atom("text/uri-list")) {
        const Atom property = req.property != None ? req.property : req.target;
        XChangeProperty(dpy, req.requestor, property, req.target, 8, PropModeReplace,
                        reinterpret_cast<const unsigned char*>(uri_list.data()), static_cast<int>(uri_list.size()));
        reply.xselection.property = property;
    }
    XSendEvent(dpy, req.requestor, False, NoEventMask, &reply);
    XFlush(dpy);
}

// Handles events (selection requests always answered) until `done` says an event was
// the awaited one; false after 60 s without it.
bool wait_for(const std::string& uri_list, const std::function<bool(const XEvent&)>& done) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < end) {
        while (XPending(dpy)) {
            XEvent e;
            XNextEvent(dpy, &e);
            if (e.type == SelectionRequest) answer(e.xselectionrequest, uri_list);
            if (done(e)) return true;
        }
        pollfd fd{ConnectionNumber(dpy), POLLIN, 0};
        poll(&fd, 1, 100);
    }
    return false;
}

bool client_message(const XEvent& e, const char* type) {
    return e.type == ClientMessage && e.xclient.message_type == atom(type);
}

// A path as a file URI's path: bytes other than letters, digits, "-._~/" as %XX
// (a space in a file name is "%20"), as a file manager writes them.
std::string uri_path(const std::string& path) {
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || std::strchr("-._~/", c)) {
            out += static_cast<char>(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "%%%02X", c);
            out += hex;
        }
    }
    return out;
}

int fail(const char* what) {
    std::fprintf(stderr, "furlab_xdnd_drop: %s\n", what);
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return fail("usage: furlab_xdnd_drop WINDOW_NAME FILE");
    dpy = XOpenDisplay(nullptr);
    if (!dpy) return fail("cannot open the display ($DISPLAY)");
    const Window root = DefaultRootWindow(dpy);
    const Window target = find_target(root, argv[1]);
    if (!target) return fail("no window of that name takes drops (XdndAware)");
    // The drag's source: a window of ours that is never shown, owning the selection.
    const Window source = XCreateSimpleWindow(dpy, root, 0, 0, 1, 1, 0, 0, 0);
    XSetSelectionOwner(dpy, atom("XdndSelection"), source, CurrentTime);
    if (XGetSelectionOwner(dpy, atom("XdndSelection")) != source) return fail("cannot own the XdndSelection");
    const std::string uri_list = "file://" + uri_path(argv[2]) + "\r\n";

    XWindowAttributes attr;
    XGetWindowAttributes(dpy, target, &attr);
    int x = 0, y = 0;
    Window child;
    XTranslateCoordinates(dpy, target, root, attr.width / 2, attr.height / 2, &x, &y, &child);

    send(target, source, "XdndEnter", 5L << 24, static_cast<long>(atom("text/uri-list")), None, None);
    send(target, source, "XdndPosition", 0, (long(x) << 16) | (y & 0xffff), CurrentTime,
         static_cast<long>(atom("XdndActionCopy")));
    bool accepted = false;
    if (!wait_for(uri_list, [&](const XEvent& e) {
            if (!client_message(e, "XdndStatus")) return false;
            accepted = e.xclient.data.l[1] & 1;
            return true;
        }))
        return fail("no XdndStatus after XdndPosition");
    if (!accepted) {
        send(target, source, "XdndLeave", 0, 0, 0, 0);
        return fail("the window does not accept the drop (XdndStatus refused)");
    }
    send(target, source, "XdndDrop", 0, CurrentTime, 0, 0);
    if (!wait_for(uri_list, [](const XEvent& e) { return client_message(e, "XdndFinished"); }))
        return fail("no XdndFinished after XdndDrop");
    XDestroyWindow(dpy, source);
    XCloseDisplay(dpy);
    return 0;
}
